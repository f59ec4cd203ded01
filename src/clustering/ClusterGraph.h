#pragma once

#include "clustering/Clustering.h"
#include "pipeline/PathGraph.h"

#include <ompl/base/PlannerTerminationCondition.h>

namespace ctopprm
{
    class ConnectionPaths;

    /// findClusterEdges of Algorithm 1, line 7: the sparse cluster graph, one
    /// vertex per cluster (vertex i is cluster i), touching clusters joined by
    /// their shortened P_min path, with the middle of its bridge as the edge's
    /// portal. Its start and goal are the clusters of the roadmap's start and goal.
    PathGraph buildClusterGraph(const Roadmap &roadmap, const Clustering &clustering,
                                const std::vector<Connection> &connections, ConnectionPaths &paths,
                                const ompl::base::PlannerTerminationCondition &ptc);
} // namespace ctopprm
