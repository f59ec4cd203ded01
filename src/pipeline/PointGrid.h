#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace ctopprm
{
    /// A uniform grid of cells over a range of points in the plane or in
    /// space, for the exact k nearest of any query point. The roadmap asks
    /// each of its vertices for its k nearest, and nanoflann's k-d tree took
    /// most of the stage's time in the plane; a grid of one or two points a
    /// cell visits the cells round the query's, ring after ring, the rows and
    /// cells of a ring that can hold a point nearer than the k-th found, and
    /// stops at the first ring that cannot (the neighbours of sixteen
    /// windows-1-3-1 roadmaps in turn 0.38 -> 0.26 ms a roadmap, of the
    /// building's 1.06 -> 0.93; docs/benchmarks.md "Sessions 25 and 26").
    template <int Dim> class PointGrid
    {
        static_assert(Dim == 2 || Dim == 3, "a grid of the plane or of space");

    public:
        /// The points \p begin .. \p begin + \p count - 1 of \p coordinates
        /// (point i at [Dim i, Dim (i + 1))), copied: the grid does not refer
        /// to \p coordinates later. The answers are exact for finite
        /// coordinates.
        PointGrid(const std::vector<double> &coordinates, std::size_t begin, std::size_t count);

        /// Appends (squared distance, point index) of the \p k points nearest
        /// \p query (all of them when there are fewer), nearest first, ties by
        /// index. The squared distance is summed over the axes in order, as
        /// nanoflann's L2_Simple_Adaptor sums it, so the two rank alike.
        void search(const double *query, std::size_t k, std::vector<std::pair<double, std::size_t>> &found) const;

        /// The points in a point's cell, itself counted, on average over the
        /// points: 2.5 to 3 for points spread evenly over their span, about
        /// the clump's size where most lie in a clump within a wide span
        /// (a search from the clump then visits them all).
        double crowding() const;

    private:
        struct Entry
        {
            std::array<double, Dim> x;
            std::size_t index;
        };

        /// The cell of coordinate \p x on \p axis, clamped to the grid.
        std::ptrdiff_t cellOf(double x, std::size_t axis) const;

        std::array<double, Dim> min_{};
        double cellSize_{1.0};
        std::array<std::ptrdiff_t, 3> cells_{1, 1, 1}; ///< cells along x, y and z (one in the plane)
        std::vector<std::size_t> cellStart_;           ///< cell c's entries: [cellStart_[c], cellStart_[c + 1])
        std::vector<Entry> entries_;                   ///< the points cell by cell, each row of x in order
    };
} // namespace ctopprm
