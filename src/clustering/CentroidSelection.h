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
    /// nearer to its own centroid. When every connection is deformable and
    /// \p splitAnyway is set (fewer clusters than the minimum), the connection
    /// with the longest P_max is split all the same. Returns nothing when no
    /// centroid is to be added.
    std::optional<Vertex> chooseCentroid(const std::vector<Connection> &connections, const Clustering &clustering,
                                         bool splitAnyway, const std::function<bool(const Connection &)> &deformable);

    /// What the clustering stage needs of the planner's settings, filled by name.
    struct RefinementSettings
    {
        unsigned int minClusters{};
        unsigned int maxClusters{};
    };

    /// The clustering stage's settings from the fields of the same names of \p settings.
    RefinementSettings refinementSettings(const CTopPRMSettings &settings);

    /// Algorithm 1, lines 2-6: clusters from the roadmap's start and goal, then one centroid at a time, each followed
    /// by an incremental re-clustering, until chooseCentroid() adds none, the maximum is reached or \p ptc fires.
    Clustering refineClusters(const Roadmap &roadmap, ConnectionPaths &paths, const RefinementSettings &settings,
                              const ompl::base::PlannerTerminationCondition &ptc);
} // namespace ctopprm
