#include "pipeline/PointGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace ctopprm
{
    namespace
    {
        /// Points a cell holds on average: the k nearest (k = 14) lie in the
        /// query's cell and the next two or three rings; larger cells cost
        /// distances, smaller ones rings (1 and 1.5 as fast on windows-1-3-1's
        /// roadmap, 2 a twentieth slower, 3 a third; docs/benchmarks.md
        /// "Session 25").
        constexpr double pointsPerCell = 1.5;
    } // namespace

    PointGrid::PointGrid(const std::vector<double> &coordinates, std::size_t begin, std::size_t count)
    {
        std::array<double, 2> max{};
        for (std::size_t a = 0; a < 2; ++a)
        {
            min_[a] = count == 0 ? 0.0 : std::numeric_limits<double>::infinity();
            max[a] = count == 0 ? 0.0 : -std::numeric_limits<double>::infinity();
        }
        for (std::size_t i = begin; i < begin + count; ++i)
            for (std::size_t a = 0; a < 2; ++a)
            {
                min_[a] = std::min(min_[a], coordinates[2 * i + a]);
                max[a] = std::max(max[a], coordinates[2 * i + a]);
            }
        // The cell's size from the area the points span, over the axes they
        // spread along (points on a line span none), and no more cells than
        // a few per point, however elongated the set.
        double area = 1.0;
        int spread = 0;
        for (std::size_t a = 0; a < 2; ++a)
            if (max[a] > min_[a])
            {
                area *= max[a] - min_[a];
                ++spread;
            }
        const double limit = 4.0 * static_cast<double>(count) + 16.0;
        cellSize_ = spread == 0 ? 1.0 : std::pow(area * pointsPerCell / static_cast<double>(count), 1.0 / spread);
        for (;;)
        {
            double total = 1.0;
            for (std::size_t a = 0; a < 2; ++a)
            {
                const double along =
                    std::min(max[a] > min_[a] ? std::floor((max[a] - min_[a]) / cellSize_) + 1.0 : 1.0, limit);
                cells_[a] = static_cast<std::ptrdiff_t>(along);
                total *= along;
            }
            if (total <= limit)
                break;
            cellSize_ *= 1.01 * std::pow(total / limit, 1.0 / spread);
        }
        // A counting sort of the points by cell, rows of x one after another.
        const auto cellCount = static_cast<std::size_t>(cells_[0] * cells_[1]);
        cellStart_.assign(cellCount + 1, 0);
        std::vector<std::size_t> cellOfPoint(count);
        for (std::size_t i = 0; i < count; ++i)
        {
            const double *x = &coordinates[2 * (begin + i)];
            cellOfPoint[i] = static_cast<std::size_t>(cellOf(x[1], 1) * cells_[0] + cellOf(x[0], 0));
            ++cellStart_[cellOfPoint[i] + 1];
        }
        for (std::size_t c = 1; c <= cellCount; ++c)
            cellStart_[c] += cellStart_[c - 1];
        entries_.resize(count);
        std::vector<std::size_t> next(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t i = 0; i < count; ++i)
        {
            const double *x = &coordinates[2 * (begin + i)];
            entries_[next[cellOfPoint[i]]++] = {{x[0], x[1]}, begin + i};
        }
    }

    std::ptrdiff_t PointGrid::cellOf(double x, std::size_t axis) const
    {
        const double t = (x - min_[axis]) / cellSize_;
        const std::ptrdiff_t last = cells_[axis] - 1;
        if (!(t > 0.0))
            return 0;
        if (t >= static_cast<double>(last))
            return last;
        return static_cast<std::ptrdiff_t>(t);
    }

    void PointGrid::search(const double *query, std::size_t k, std::vector<std::pair<double, std::size_t>> &found) const
    {
        if (k == 0 || entries_.empty())
            return;
        // The nearest so far, nearest first, from found[first] on.
        const auto first = static_cast<std::ptrdiff_t>(found.size());
        std::size_t have = 0;
        auto visit = [&](std::ptrdiff_t row, std::ptrdiff_t from, std::ptrdiff_t to) {
            const auto end = cellStart_[static_cast<std::size_t>(row + to + 1)];
            for (auto i = cellStart_[static_cast<std::size_t>(row + from)]; i < end; ++i)
            {
                const Entry &e = entries_[i];
                const double dx = query[0] - e.x[0];
                const double dy = query[1] - e.x[1];
                const std::pair<double, std::size_t> entry{dx * dx + dy * dy, e.index};
                if (have == k)
                {
                    if (!(entry < found.back()))
                        continue;
                }
                else
                {
                    found.emplace_back();
                    ++have;
                }
                // Into place from the back, the farthest found dropped when full.
                auto place = static_cast<std::ptrdiff_t>(found.size()) - 1;
                for (; place > first && entry < found[static_cast<std::size_t>(place - 1)]; --place)
                    found[static_cast<std::size_t>(place)] = found[static_cast<std::size_t>(place - 1)];
                found[static_cast<std::size_t>(place)] = entry;
            }
        };
        const std::array<std::ptrdiff_t, 2> at{cellOf(query[0], 0), cellOf(query[1], 1)};
        // A point is filed by a division, a cell's side placed by a product:
        // every distance to a side is taken this much shorter, far above
        // their rounding, so a point just past a side is still looked at.
        const double margin =
            1e-9 *
            (cellSize_ + std::max({1.0, std::abs(query[0]), std::abs(query[1]), std::abs(min_[0]), std::abs(min_[1])}));
        // The least squared distance from the query, along an axis, to cell c of it.
        auto gap = [&](std::size_t axis, std::ptrdiff_t c) {
            double g = 0.0;
            if (c < at[axis])
                g = query[axis] - (min_[axis] + static_cast<double>(c + 1) * cellSize_);
            else if (c > at[axis])
                g = min_[axis] + static_cast<double>(c) * cellSize_ - query[axis];
            g -= margin;
            return g > 0.0 ? g * g : 0.0;
        };
        // Whether a point this far (squared) may be nearer than the k-th found.
        auto mayBeNearer = [&](double least) { return have < k || least <= found.back().first; };
        // The cells ring after ring round the query's (ring r: r cells away
        // along one axis, no farther along the other), while a ring can hold
        // a point nearer than the k-th found; within a ring, the rows and
        // cells that can.
        for (std::ptrdiff_t r = 0;; ++r)
        {
            if (r > 0)
            {
                double reach = std::numeric_limits<double>::infinity();
                for (std::size_t a = 0; a < 2; ++a)
                {
                    if (at[a] - r >= 0)
                        reach = std::min(reach, gap(a, at[a] - r));
                    if (at[a] + r < cells_[a])
                        reach = std::min(reach, gap(a, at[a] + r));
                }
                if (reach == std::numeric_limits<double>::infinity() || !mayBeNearer(reach))
                    return;
            }
            const std::ptrdiff_t x0 = at[0] - r;
            const std::ptrdiff_t x1 = at[0] + r;
            for (std::ptrdiff_t y = std::max<std::ptrdiff_t>(at[1] - r, 0); y <= std::min(at[1] + r, cells_[1] - 1);
                 ++y)
            {
                const double gy = gap(1, y);
                if (!mayBeNearer(gy))
                    continue;
                const std::ptrdiff_t row = y * cells_[0];
                if (std::abs(y - at[1]) == r)
                {
                    // The ring's top or bottom row, as far along x as a nearer point can lie.
                    std::ptrdiff_t from = std::max<std::ptrdiff_t>(x0, 0);
                    std::ptrdiff_t to = std::min(x1, cells_[0] - 1);
                    if (have == k)
                    {
                        const double along = std::sqrt(std::max(found.back().first - gy, 0.0)) + margin;
                        from = std::max(from, cellOf(query[0] - along, 0));
                        to = std::min(to, cellOf(query[0] + along, 0));
                    }
                    if (from <= to)
                        visit(row, from, to);
                    continue;
                }
                // The two ends of a row between.
                if (x0 >= 0 && mayBeNearer(gy + gap(0, x0)))
                    visit(row, x0, x0);
                if (x1 < cells_[0] && mayBeNearer(gy + gap(0, x1)))
                    visit(row, x1, x1);
            }
        }
    }
} // namespace ctopprm
