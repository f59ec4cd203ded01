#pragma once

#include "Clustering.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <boost/graph/adjacency_list.hpp>

#include <memory>

namespace ctopprm
{
    class ConnectionPaths;

    struct ClusterGraphEdge
    {
        /// The connection between the two centroids, from the lower cluster id to the higher.
        std::shared_ptr<const ompl::geometric::PathGeometric> path;
        double length{0.0};
    };

    /// The sparse graph of Algorithm 1, line 7: one vertex per cluster (vertex
    /// i is cluster i), an edge between touching clusters.
    using ClusterGraph =
        boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, ClusterGraphEdge>;

    /// findClusterEdges of Algorithm 1: touching clusters are joined by their
    /// shortened P_min path.
    ClusterGraph buildClusterGraph(const Clustering &clustering, const std::vector<Connection> &connections,
                                   ConnectionPaths &paths, const ompl::base::PlannerTerminationCondition &ptc);
} // namespace ctopprm
