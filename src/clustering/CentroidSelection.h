#pragma once

#include "clustering/Clustering.h"

#include <ctopprm/CTopPRMSettings.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <functional>
#include <optional>

namespace ctopprm
{
    class ConnectionPaths;

    /// addCentroids of Algorithm 3. Connections are taken by decreasing
    /// P_max / P_min cost ratio; the first whose P_min and P_max are not
    /// \p deformable gives the new centroid: the end of its P_max bridge
    /// nearer to its own centroid. Returns nothing when no centroid is to be
    /// added.
    std::optional<Vertex> chooseCentroid(const std::vector<Connection> &connections, const Clustering &clustering,
                                         const std::function<bool(const Connection &)> &deformable);

    /// Below the minimum number of clusters, when every connection is
    /// deformable: the connection with the longest P_max is split all the
    /// same, at the end of that bridge nearer to its own centroid. Nothing
    /// when no bridge end is free of a centroid.
    std::optional<Vertex> chooseLongestConnectionCentroid(const std::vector<Connection> &connections,
                                                          const Clustering &clustering);

    /// A split for a cluster that wraps round an obstacle: cycles are taken
    /// widest first; the first whose two tree paths are not \p deformable
    /// gives the new centroid, the end of its edge farther from the centroid.
    /// Returns nothing when no cycle is to be split.
    std::optional<Vertex> chooseCycleCentroid(const std::vector<ClusterCycle> &cycles, const Clustering &clustering,
                                              const std::function<bool(const ClusterCycle &)> &deformable);

    /// What the clustering stage needs of the planner's settings, filled by name.
    struct RefinementSettings
    {
        unsigned int minClusters{};
        unsigned int maxClusters{};
    };

    /// The cycles of each cluster tested for a wrap round an obstacle,
    /// widest first. One was too few: a cluster through two windows of a
    /// wall 1.5 m thick closes a cycle round the wall between them whose
    /// two branches run either side of it, about as wide as a short fat
    /// cycle in open space (1-3-1, seed 1). The deformable ones are mostly
    /// answered by the equal-fraction test without shortening.
    constexpr std::size_t cyclesPerCluster = 3;

    /// The clustering stage's settings from the fields of the same names of \p settings.
    RefinementSettings refinementSettings(const CTopPRMSettings &settings);

    /// Algorithm 1, lines 2-6: clusters from the roadmap's start and goal, then
    /// one centroid at a time, each followed by an incremental re-clustering:
    /// chooseCentroid() first, then, where every connection is deformable,
    /// chooseCycleCentroid() (a departure from the paper: a cluster that
    /// wraps round an obstacle hides a class from the cluster graph), then
    /// below the minimum chooseLongestConnectionCentroid(). It stops when none is
    /// added, at the maximum or when \p ptc fires.
    Clustering refineClusters(const Roadmap &roadmap, ConnectionPaths &paths, const RefinementSettings &settings,
                              const ompl::base::PlannerTerminationCondition &ptc);
} // namespace ctopprm
