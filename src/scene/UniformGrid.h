#pragma once

#include <ctopprm/scene/Scene.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace ctopprm::scene
{
    /// A uniform grid of cubic cells over axis-aligned boxes, each cell
    /// listing the boxes that meet it: the broad phase of the analytic
    /// collision back end for states (three in four of a windows solve's
    /// checks), where the tree's descent costs more than the one to eight
    /// cells a sphere meets (building: 0.12 -> 0.05 us a state). Built once;
    /// queries are const and keep no state, so they may run on several
    /// threads.
    class UniformGrid
    {
    public:
        /// About \p cellsPerBox cells for each box, at most \p maxCells in all.
        explicit UniformGrid(const std::vector<AlignedBox> &boxes, double cellsPerBox = 64.0,
                             std::size_t maxCells = std::size_t{1} << 18);

        /// Calls \p visit(index) once for every box that overlaps \p query,
        /// until it returns false; returns false when it was stopped, true
        /// when it was not, nothing (and visits none) when \p query is wider
        /// than a cell on some axis. A query no wider meets at most two cells
        /// an axis, eight in all.
        template <typename Visit> std::optional<bool> visitOverlapping(const AlignedBox &query, Visit &&visit) const
        {
            if (boxes_.empty() || !query.overlaps(bounds_))
                return true;
            if (((query.max - query.min).array() > cellSize_).any())
                return std::nullopt;
            const auto lo = cellOf(query.min);
            const auto hi = cellOf(query.max);
            for (int z = lo[2]; z <= hi[2]; ++z)
                for (int y = lo[1]; y <= hi[1]; ++y)
                    for (int x = lo[0]; x <= hi[0]; ++x)
                    {
                        const std::size_t cell = index({x, y, z});
                        for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k)
                        {
                            const std::uint32_t b = items_[k];
                            const AlignedBox &box = boxes_[b];
                            if (!query.overlaps(box))
                                continue;
                            // A box that meets several of the cells is visited
                            // in the one holding the low corner of its overlap
                            // with the query.
                            if (index(cellOf(query.min.cwiseMax(box.min))) != cell)
                                continue;
                            if (!visit(b))
                                return false;
                        }
                    }
            return true;
        }

    private:
        using Cell = std::array<int, 3>;

        /// The cell holding \p p, clamped to the grid.
        Cell cellOf(const Eigen::Vector3d &p) const
        {
            Cell c{};
            for (int a = 0; a < 3; ++a)
            {
                // Truncation is the floor from 0 on.
                const double at = (p[a] - bounds_.min[a]) * inverseCellSize_;
                c[a] = at < 0.0 ? 0 : at >= cells_[a] ? cells_[a] - 1 : static_cast<int>(at);
            }
            return c;
        }

        std::size_t index(const Cell &c) const
        {
            return (static_cast<std::size_t>(c[2]) * static_cast<std::size_t>(cells_[1]) +
                    static_cast<std::size_t>(c[1])) *
                       static_cast<std::size_t>(cells_[0]) +
                   static_cast<std::size_t>(c[0]);
        }

        std::vector<AlignedBox> boxes_;
        AlignedBox bounds_{};  ///< of all the boxes
        double cellSize_{1.0}; ///< the cells' edge
        double inverseCellSize_{1.0};
        Cell cells_{1, 1, 1};              ///< along each axis
        std::vector<std::uint32_t> start_; ///< cell c's boxes are items_[start_[c], start_[c + 1])
        std::vector<std::uint32_t> items_;
    };
} // namespace ctopprm::scene
