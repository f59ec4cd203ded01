#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace ctopprm
{
    /// A uniform grid of cells over a range of points in the plane, for the
    /// exact k nearest of any query point. The roadmap asks each of its
    /// vertices for its k nearest: in the plane nanoflann's k-d tree took
    /// most of the stage's time, where a grid of one or two points a cell
    /// visits the cells round the query's, ring after ring, and stops when
    /// no cell farther out can hold a nearer point (docs/benchmarks.md,
    /// "Session 25"; in space the grid was no faster than the tree).
    class PointGrid
    {
    public:
        /// The points \p begin .. \p begin + \p count - 1 of \p coordinates
        /// (point i at [2 i, 2 i + 2)), copied: the grid does not refer to \p
        /// coordinates later. Finite coordinates only.
        PointGrid(const std::vector<double> &coordinates, std::size_t begin, std::size_t count);

        /// Appends (squared distance, point index) of the \p k points nearest
        /// \p query (all of them when there are fewer), nearest first, ties by
        /// index. The squared distance is summed over the axes in order, as
        /// nanoflann's L2_Simple_Adaptor sums it, so the two rank alike.
        void search(const double *query, std::size_t k, std::vector<std::pair<double, std::size_t>> &found) const;

    private:
        struct Entry
        {
            std::array<double, 2> x;
            std::size_t index;
        };

        /// The cell of coordinate \p x on \p axis, clamped to the grid.
        std::ptrdiff_t cellOf(double x, std::size_t axis) const;

        std::array<double, 2> min_{};
        double cellSize_{1.0};
        std::array<std::ptrdiff_t, 2> cells_{1, 1}; ///< cells along x and y
        std::vector<std::size_t> cellStart_;        ///< cell c's entries: [cellStart_[c], cellStart_[c + 1])
        std::vector<Entry> entries_;                ///< the points cell by cell, each row of x in order
    };
} // namespace ctopprm
