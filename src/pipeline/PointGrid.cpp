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
        /// distances, smaller ones rings (the neighbours of windows-1-3-1's
        /// roadmap as fast with 1 and 1.5, a twentieth slower with 2, a third
        /// with 3; the building's fastest with 2, 2 % slower with 1.5 or 2.5,
        /// 8 % with 1; docs/benchmarks.md "Session 25").
        template <int Dim> constexpr double pointsPerCell = Dim == 2 ? 1.5 : 2.0;
    } // namespace

    template <int Dim>
    PointGrid<Dim>::PointGrid(const std::vector<double> &coordinates, std::size_t begin, std::size_t count)
    {
        constexpr auto dim = static_cast<std::size_t>(Dim);
        std::array<double, Dim> max{};
        for (std::size_t a = 0; a < dim; ++a)
        {
            min_[a] = count == 0 ? 0.0 : std::numeric_limits<double>::infinity();
            max[a] = count == 0 ? 0.0 : -std::numeric_limits<double>::infinity();
        }
        // The span of the finite coordinates: a point off it (not finite,
        // against the constructor's terms) is filed in a cell at its edge.
        for (std::size_t i = begin; i < begin + count; ++i)
            for (std::size_t a = 0; a < dim; ++a)
                if (std::isfinite(coordinates[dim * i + a]))
                {
                    min_[a] = std::min(min_[a], coordinates[dim * i + a]);
                    max[a] = std::max(max[a], coordinates[dim * i + a]);
                }
        for (std::size_t a = 0; a < dim; ++a)
            if (!(min_[a] <= max[a]))
                min_[a] = max[a] = 0.0;
        // The cell's size from the measure the points span, over the axes
        // they spread along (points on a line span no area), and no more
        // cells than a few per point, however elongated the set.
        double measure = 1.0;
        int spread = 0;
        for (std::size_t a = 0; a < dim; ++a)
            if (max[a] > min_[a])
            {
                measure *= max[a] - min_[a];
                ++spread;
            }
        const double limit = 4.0 * static_cast<double>(count) + 16.0;
        cellSize_ =
            spread == 0 ? 1.0 : std::pow(measure * pointsPerCell<Dim> / static_cast<double>(count), 1.0 / spread);
        // A span too small for its measure (under- or overflowing) is one cell.
        if (!(cellSize_ > 0.0) || !std::isfinite(cellSize_))
            cellSize_ = std::numeric_limits<double>::max();
        for (;;)
        {
            double total = 1.0;
            for (std::size_t a = 0; a < dim; ++a)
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
        const auto cellCount = static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2]);
        cellStart_.assign(cellCount + 1, 0);
        std::vector<std::size_t> cellOfPoint(count);
        for (std::size_t i = 0; i < count; ++i)
        {
            const double *x = &coordinates[dim * (begin + i)];
            std::ptrdiff_t z = 0;
            if constexpr (Dim == 3)
                z = cellOf(x[2], 2);
            cellOfPoint[i] = static_cast<std::size_t>((z * cells_[1] + cellOf(x[1], 1)) * cells_[0] + cellOf(x[0], 0));
            ++cellStart_[cellOfPoint[i] + 1];
        }
        for (std::size_t c = 1; c <= cellCount; ++c)
            cellStart_[c] += cellStart_[c - 1];
        entries_.resize(count);
        std::vector<std::size_t> next(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t i = 0; i < count; ++i)
        {
            Entry &e = entries_[next[cellOfPoint[i]]++];
            std::copy_n(&coordinates[dim * (begin + i)], dim, e.x.begin());
            e.index = begin + i;
        }
    }

    template <int Dim> double PointGrid<Dim>::crowding() const
    {
        double shared = 0.0;
        for (std::size_t c = 0; c + 1 < cellStart_.size(); ++c)
        {
            const auto n = static_cast<double>(cellStart_[c + 1] - cellStart_[c]);
            shared += n * n;
        }
        return entries_.empty() ? 0.0 : shared / static_cast<double>(entries_.size());
    }

    template <int Dim> std::ptrdiff_t PointGrid<Dim>::cellOf(double x, std::size_t axis) const
    {
        const double t = (x - min_[axis]) / cellSize_;
        const std::ptrdiff_t last = cells_[axis] - 1;
        if (!(t > 0.0))
            return 0;
        if (t >= static_cast<double>(last))
            return last;
        return static_cast<std::ptrdiff_t>(t);
    }

    template <int Dim>
    void PointGrid<Dim>::search(const double *query, std::size_t k,
                                std::vector<std::pair<double, std::size_t>> &found) const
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
                double d2 = 0.0;
                for (std::size_t a = 0; a < static_cast<std::size_t>(Dim); ++a)
                {
                    const double d = query[a] - e.x[a];
                    d2 += d * d;
                }
                const std::pair<double, std::size_t> entry{d2, e.index};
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
        std::array<std::ptrdiff_t, 3> at{cellOf(query[0], 0), cellOf(query[1], 1), 0};
        if constexpr (Dim == 3)
            at[2] = cellOf(query[2], 2);
        // A point is filed by a division, a cell's side placed by a product:
        // every distance to a side is taken this much shorter, far above
        // their rounding, so a point just past a side is still looked at.
        double scale = 1.0;
        for (std::size_t a = 0; a < static_cast<std::size_t>(Dim); ++a)
            scale = std::max({scale, std::abs(query[a]), std::abs(min_[a])});
        const double margin = 1e-9 * (cellSize_ + scale);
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
        // along some axis and no farther along any), while a ring can hold a
        // point nearer than the k-th found; within a ring, the rows and cells
        // that can.
        for (std::ptrdiff_t r = 0;; ++r)
        {
            if (r > 0)
            {
                double reach = std::numeric_limits<double>::infinity();
                for (std::size_t a = 0; a < static_cast<std::size_t>(Dim); ++a)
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
            for (std::ptrdiff_t z = std::max<std::ptrdiff_t>(at[2] - r, 0); z <= std::min(at[2] + r, cells_[2] - 1);
                 ++z)
            {
                const double gz = Dim == 3 ? gap(2, z) : 0.0;
                if (!mayBeNearer(gz))
                    continue;
                for (std::ptrdiff_t y = std::max<std::ptrdiff_t>(at[1] - r, 0); y <= std::min(at[1] + r, cells_[1] - 1);
                     ++y)
                {
                    const double gyz = gz + gap(1, y);
                    if (!mayBeNearer(gyz))
                        continue;
                    const std::ptrdiff_t row = (z * cells_[1] + y) * cells_[0];
                    if (std::abs(y - at[1]) == r || (Dim == 3 && std::abs(z - at[2]) == r))
                    {
                        // A row on the ring's face, as far along x as a nearer point can lie.
                        std::ptrdiff_t from = std::max<std::ptrdiff_t>(x0, 0);
                        std::ptrdiff_t to = std::min(x1, cells_[0] - 1);
                        if (have == k)
                        {
                            const double along = std::sqrt(std::max(found.back().first - gyz, 0.0)) + margin;
                            from = std::max(from, cellOf(query[0] - along, 0));
                            to = std::min(to, cellOf(query[0] + along, 0));
                        }
                        if (from <= to)
                            visit(row, from, to);
                        continue;
                    }
                    // The two ends of a row inside the ring.
                    if (x0 >= 0 && mayBeNearer(gyz + gap(0, x0)))
                        visit(row, x0, x0);
                    if (x1 < cells_[0] && mayBeNearer(gyz + gap(0, x1)))
                        visit(row, x1, x1);
                }
            }
        }
    }

    template class PointGrid<2>;
    template class PointGrid<3>;
} // namespace ctopprm
