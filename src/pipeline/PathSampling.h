#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <boost/container/small_vector.hpp>

#include <utility>
#include <vector>

namespace ctopprm
{
    /// What a path's sampling keeps per vertex, inline up to 32 vertices:
    /// the filtering samples thousands of paths of a dozen vertices a solve,
    /// and an allocation each was a tenth of the poles' allocations.
    template <typename T> using PerVertex = boost::container::small_vector<T, 32>;

    /// The paper's UVD parametrisation of a path: its states at \p count
    /// evenly spaced arc-length fractions 0, 1/(count-1), ..., 1, computed on
    /// demand, so a fine resolution costs memory for the path's vertices only.
    class ArcLengthSamples
    {
    public:
        /// \p count >= 2; \p path must outlive this.
        ArcLengthSamples(const ompl::geometric::PathGeometric &path, std::size_t count);

        std::size_t size() const { return count_; }
        /// Sets the number of samples, \p count >= 2.
        void resize(std::size_t count) { count_ = count; }
        /// The path's length, summed as PathGeometric::length() sums it.
        double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
        /// Writes sample \p k (< size()) into \p out. Not for concurrent
        /// calls: each remembers where its search ended.
        void state(std::size_t k, ompl::base::State *out) const;
        /// The first and the last sample on the path segment that holds
        /// sample \p k (< size()): they and the samples between lie on one
        /// straight piece, the one state() interpolates them on.
        std::pair<std::size_t, std::size_t> onSegment(std::size_t k) const;
        const ompl::base::SpaceInformationPtr &spaceInformation() const { return path_.getSpaceInformation(); }

    private:
        const ompl::geometric::PathGeometric &path_;
        PerVertex<double> cumulative_; ///< arc length at each vertex
        /// The segment [cumulative_[s], cumulative_[s + 1]] that holds sample
        /// \p k, and its arc length.
        std::size_t segmentOf(std::size_t k, double &at) const;

        std::size_t count_;
        mutable std::size_t segmentHint_{0}; ///< the last sample's segment, where the next one's search starts
    };

    /// \p path with every segment split into pieces no longer than \p spacing,
    /// computed on demand (a path densified at a fine resolution would be
    /// hundreds of thousands of states to allocate and free). The original
    /// vertices are points of it, so each piece lies on a checked motion. The
    /// interior points are not checked: a discrete motion validator may have
    /// passed a motion that grazes an obstacle between its checks, so a caller
    /// that keeps one must check it (the shortening keeps only points that
    /// ended a checked motion).
    class DensePoints
    {
    public:
        /// \p spacing > 0; \p path must outlive this.
        DensePoints(const ompl::geometric::PathGeometric &path, double spacing);

        std::size_t size() const { return first_.empty() ? 0 : first_.back() + 1; }
        /// Writes point \p k (< size()) into \p out.
        void state(std::size_t k, ompl::base::State *out) const;
        /// The index among the points of the path's vertex \p vertex.
        std::size_t vertexPoint(std::size_t vertex) const { return first_[vertex]; }
        /// The last vertex of the path at or before point \p k. Not for
        /// concurrent calls (nor state()): each remembers where its search ended.
        std::size_t vertexAt(std::size_t k) const;

    private:
        const ompl::geometric::PathGeometric &path_;
        PerVertex<std::size_t> first_;      ///< the index of each vertex among the points
        mutable std::size_t vertexHint_{0}; ///< the last point's vertex, where the next one's search starts
    };
} // namespace ctopprm
