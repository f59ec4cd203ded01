#pragma once

#include "pipeline/Roadmap.h"

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include <memory>
#include <vector>

namespace ctopprm
{
    /// The k nearest roadmap vertices of a roadmap vertex, by the space's
    /// distance. In OMPL's R^n space (RealVectorStateSpace itself, whose
    /// distance is Euclidean) a forest of indices over a copy of the
    /// coordinates, uniform grids (PointGrid) in R^2 and R^3 and nanoflann
    /// k-d trees in higher dimensions; in any other space OMPL's GNAT. All
    /// give the exact k nearest, nearest first, so the roadmap is the same
    /// either way (exact distance ties aside); the k-d trees take about a
    /// third of GNAT's time, the grids a third of the trees' in the plane and
    /// six sevenths in space.
    class NeighbourIndex
    {
    public:
        explicit NeighbourIndex(const Roadmap &roadmap);
        ~NeighbourIndex();
        NeighbourIndex(const NeighbourIndex &) = delete;
        NeighbourIndex &operator=(const NeighbourIndex &) = delete;

        /// Adds roadmap vertex \p v. Vertices are added in index order, each
        /// once, from 0; std::invalid_argument otherwise.
        void add(Vertex v);
        /// Room for \p count more vertices (see Roadmap::reserve).
        void reserve(std::size_t count);
        /// The \p k indexed vertices nearest \p v (an indexed vertex, so \p v
        /// itself is among them), nearest first, into \p out.
        void nearestK(Vertex v, std::size_t k, std::vector<Vertex> &out);

    private:
        class Forest;
        template <typename Index> class ForestOf;

        const Roadmap &roadmap_;
        Vertex added_{0};
        std::unique_ptr<Forest> forest_;
        std::unique_ptr<ompl::NearestNeighborsGNATNoThreadSafety<Vertex>> gnat_;
    };
} // namespace ctopprm
