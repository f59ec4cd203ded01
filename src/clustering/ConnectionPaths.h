#pragma once

#include "clustering/Clustering.h"
#include "pipeline/StatePool.h"

#include <ctopprm/PlannerStatistics.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace ctopprm
{
    /// The paths of cluster connections (centroid ... u, v ... centroid),
    /// shortened once and remembered by their roadmap vertices, and the UVD
    /// answers between them. A clustering pass that leaves a pair of clusters
    /// alone leaves its P_min and P_max unchanged, so nothing is checked twice.
    /// Two paths are shortened only when their chords at equal fractions are
    /// not all free as they are.
    /// Each UVD check it runs (cache hits not counted) is reported into the
    /// statistics.
    class ConnectionPaths
    {
    public:
        ConnectionPaths(const Roadmap &roadmap, double uvdResolution, PlannerStatistics &statistics);

        /// The shortened path of \p bridge under \p clustering.
        std::shared_ptr<const ompl::geometric::PathGeometric> path(const Clustering &clustering,
                                                                   const ClusterBridge &bridge,
                                                                   const ompl::base::PlannerTerminationCondition &ptc);

        /// Whether P_min and P_max of \p connection are UVD-deformable into each
        /// other; nothing when \p ptc fired before the answer was known.
        std::optional<bool> deformable(const Clustering &clustering, const Connection &connection,
                                       const ompl::base::PlannerTerminationCondition &ptc);

        /// Whether the two tree paths of \p cycle (centroid ... u, v and
        /// centroid ... v) are UVD-deformable into each other: when not, the
        /// cluster wraps round an obstacle. Nothing when \p ptc fired first.
        std::optional<bool> deformable(const Clustering &clustering, const ClusterCycle &cycle,
                                       const ompl::base::PlannerTerminationCondition &ptc);

    private:
        /// Whether the paths through the two vertex lists, shortened, are deformable; answers remembered.
        std::optional<bool> deformable(std::pair<std::vector<Vertex>, std::vector<Vertex>> key,
                                       const ompl::base::PlannerTerminationCondition &ptc);

        /// The path through \p vertices, shortened, from the cache when it is there.
        std::shared_ptr<const ompl::geometric::PathGeometric>
        shortened(const std::vector<Vertex> &vertices, const ompl::base::PlannerTerminationCondition &ptc);
        /// The same, given that path (\p raw) when it is built already.
        std::shared_ptr<const ompl::geometric::PathGeometric>
        shortened(const std::vector<Vertex> &vertices, const ompl::geometric::PathGeometric &raw,
                  const ompl::base::PlannerTerminationCondition &ptc);
        /// \p raw (the path through \p vertices) shortened, and remembered unless ptc cut it short.
        std::shared_ptr<const ompl::geometric::PathGeometric>
        shortenAndKeep(const std::vector<Vertex> &vertices, const ompl::geometric::PathGeometric &raw,
                       const ompl::base::PlannerTerminationCondition &ptc);

        const Roadmap &roadmap_;
        double uvdResolution_;
        PlannerStatistics &statistics_;
        StatePool pool_; ///< the shortenings' and the UVD checks' scratch states
        std::map<std::vector<Vertex>, std::shared_ptr<const ompl::geometric::PathGeometric>> paths_;
        std::map<std::pair<std::vector<Vertex>, std::vector<Vertex>>, bool> deformable_;
    };
} // namespace ctopprm
