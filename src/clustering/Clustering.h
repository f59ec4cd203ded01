#pragma once

#include "pipeline/Roadmap.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include <functional>
#include <vector>

namespace ctopprm
{
    /// The shortest-path forest of Algorithm 2: every roadmap vertex belongs
    /// to the cluster of its nearest centroid by roadmap distance.
    struct Clustering
    {
        static constexpr int unreached = -1;

        std::vector<Vertex> centroids; ///< cluster id -> its centroid
        std::vector<int> cluster;      ///< vertex -> cluster id, or unreached
        std::vector<double> distance;  ///< vertex -> roadmap distance to its centroid
        std::vector<Vertex> parent;    ///< vertex -> next vertex towards its centroid (itself at a centroid)

        std::size_t clusterCount() const { return centroids.size(); }
        bool isCentroid(Vertex v) const { return cluster[v] != unreached && parent[v] == v; }
    };

    /// One multi-source Dijkstra from all \p centroids at once, O(E log V).
    /// When \p ptc fires it stops: the vertices not yet settled may be
    /// unreached or in a cluster that is not their nearest.
    Clustering clusterRoadmap(const RoadmapGraph &graph, const std::vector<Vertex> &centroids,
                              const ompl::base::PlannerTerminationCondition &ptc);

    /// Makes \p centroid the centroid of a new cluster and updates \p clustering
    /// in place: a Dijkstra from the new centroid that visits only the vertices
    /// it comes nearer to, with the same result as clusterRoadmap() on all
    /// centroids (exact distance ties aside). Stops as clusterRoadmap() does.
    void addCentroid(const RoadmapGraph &graph, Clustering &clustering, Vertex centroid,
                     const ompl::base::PlannerTerminationCondition &ptc);

    /// A roadmap edge (u, v) that joins cluster a (of u) to cluster b (of v), a < b.
    struct ClusterBridge
    {
        Vertex u;
        Vertex v;
        double cost; ///< distance(u) + |uv| + distance(v): centroid a to centroid b through this edge
    };

    /// The cheapest and the most expensive bridges between two touching
    /// clusters: the paper's P_min and P_max.
    struct Connection
    {
        int a;
        int b;
        ClusterBridge shortest;
        ClusterBridge longest;
    };

    /// How far apart two bridges of one pair of clusters are.
    using BridgeDistance = std::function<double(const ClusterBridge &, const ClusterBridge &)>;

    /// Every pair of touching clusters, ordered by (a, b), from the final
    /// distances (never tentative ones); nothing when \p ptc fires first (a
    /// large roadmap's edges take ms). With \p bridgeDistance, a pair whose
    /// bridge farthest from its P_min is neither P_min nor P_max is listed a
    /// second time, with that bridge as its longest: two clusters that touch
    /// through two windows of similar cost may have P_min and P_max in one
    /// window (a departure from the paper, docs/algorithm.md).
    std::vector<Connection> findConnections(const RoadmapGraph &graph, const Clustering &clustering,
                                            const ompl::base::PlannerTerminationCondition &ptc,
                                            const BridgeDistance &bridgeDistance = {});

    /// The roadmap vertices of a bridge's path: centroid a ... u, v ... centroid b.
    std::vector<Vertex> bridgePath(const Clustering &clustering, const ClusterBridge &bridge);

    /// A roadmap edge (u, v) inside one cluster that its shortest-path tree
    /// does not use: with the tree paths from the centroid to u and to v it
    /// closes a cycle, which may go round an obstacle.
    struct ClusterCycle
    {
        int cluster;
        Vertex u;
        Vertex v;
        double length; ///< of the cycle: distance(u) + |uv| + distance(v) - 2 distance(their last common tree vertex)
        /// How far apart its two tree branches run: the distance between the
        /// vertices halfway along each, from their last common vertex.
        double width;
    };

    /// The distance in the space between two roadmap vertices.
    using VertexDistance = std::function<double(Vertex, Vertex)>;

    /// For each cluster, its \p perCluster widest cycles (by \p distance),
    /// widest first, in cluster order, no two with their halfway vertices
    /// nearer than half the narrower's width (one cycle closed by edges side
    /// by side); nothing when \p
    /// ptc fires first (O(edges x tree depth)). Width, not length: a cluster's longest cycles are mostly
    /// thin ones between two tree branches that fan out side by side, while
    /// one round an obstacle has branches as far apart as the obstacle is
    /// wide (docs/benchmarks.md, "The widest cycle").
    std::vector<ClusterCycle> widestCycles(const RoadmapGraph &graph, const Clustering &clustering,
                                           const VertexDistance &distance, std::size_t perCluster,
                                           const ompl::base::PlannerTerminationCondition &ptc);

    /// The two tree paths of \p cycle: centroid ... u, v and centroid ... v.
    std::pair<std::vector<Vertex>, std::vector<Vertex>> cyclePaths(const Clustering &clustering,
                                                                   const ClusterCycle &cycle);
} // namespace ctopprm
