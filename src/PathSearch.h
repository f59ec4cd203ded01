#pragma once

#include "ClusterGraph.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include <vector>

namespace ctopprm
{
    /// A simple path of the cluster graph, as cluster ids, and its length.
    struct ClusterPath
    {
        std::vector<std::size_t> clusters;
        double length{0.0};
    };

    /// findDistinctPaths of Algorithm 1: a depth-first search for the simple
    /// paths from \p start to \p goal no longer than \p maxLength. A path's
    /// visited set is its own, so a cluster is reused on other branches;
    /// reaching the goal ends a branch; every hop's length is counted, the
    /// last one included. \p start != \p goal. Stops after \p maxPaths paths or when \p ptc fires.
    std::vector<ClusterPath> findClusterPaths(const ClusterGraph &graph, std::size_t start, std::size_t goal,
                                              double maxLength, std::size_t maxPaths,
                                              const ompl::base::PlannerTerminationCondition &ptc);

    /// The roadmap path of \p clusterPath: the edges' connection paths joined end to end.
    ompl::geometric::PathGeometric assemblePath(const ompl::base::SpaceInformationPtr &si, const ClusterGraph &graph,
                                                const ClusterPath &clusterPath);
} // namespace ctopprm
