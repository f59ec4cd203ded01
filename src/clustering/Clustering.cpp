#include "clustering/Clustering.h"

#include "pipeline/PeriodicCheck.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <queue>

namespace ctopprm
{
    namespace
    {
        using Entry = std::pair<double, Vertex>;
        using Heap = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;

        /// Dijkstra over the seeds already in \p heap. An entry whose distance is
        /// no longer its vertex's is stale and skipped, so a vertex pushed twice
        /// is settled once, at its final distance.
        void settle(const RoadmapGraph &graph, Clustering &c, Heap &heap,
                    const ompl::base::PlannerTerminationCondition &ptc)
        {
            PeriodicCheck stop(ptc, 256);
            while (!heap.empty() && !stop.fired())
            {
                const auto [d, u] = heap.top();
                heap.pop();
                if (d > c.distance[u])
                    continue;
                for (const auto e : boost::make_iterator_range(boost::out_edges(u, graph)))
                {
                    const Vertex n = boost::target(e, graph);
                    const double candidate = d + graph[e].length;
                    if (candidate < c.distance[n])
                    {
                        c.distance[n] = candidate;
                        c.cluster[n] = c.cluster[u];
                        c.parent[n] = u;
                        heap.emplace(candidate, n);
                    }
                }
            }
        }

        void seed(Clustering &c, Vertex centroid, Heap &heap)
        {
            c.cluster[centroid] = static_cast<int>(c.centroids.size());
            c.centroids.push_back(centroid);
            c.distance[centroid] = 0.0;
            c.parent[centroid] = centroid;
            heap.emplace(0.0, centroid);
        }
    } // namespace

    Clustering clusterRoadmap(const RoadmapGraph &graph, const std::vector<Vertex> &centroids,
                              const ompl::base::PlannerTerminationCondition &ptc)
    {
        const std::size_t n = boost::num_vertices(graph);
        Clustering c;
        c.cluster.assign(n, Clustering::unreached);
        c.distance.assign(n, std::numeric_limits<double>::infinity());
        c.parent.resize(n);
        for (std::size_t v = 0; v < n; ++v)
            c.parent[v] = v;
        Heap heap;
        for (Vertex centroid : centroids)
            seed(c, centroid, heap);
        settle(graph, c, heap, ptc);
        return c;
    }

    void addCentroid(const RoadmapGraph &graph, Clustering &clustering, Vertex centroid,
                     const ompl::base::PlannerTerminationCondition &ptc)
    {
        Heap heap;
        seed(clustering, centroid, heap);
        settle(graph, clustering, heap, ptc);
    }

    std::vector<Connection> findConnections(const RoadmapGraph &graph, const Clustering &c,
                                            const ompl::base::PlannerTerminationCondition &ptc,
                                            const BridgeDistance &bridgeDistance)
    {
        // The bridges, sorted by their pair of clusters (in edge order within
        // a pair), one run a pair: a pass over an array where a map of pairs
        // and a list of bridges for each cost a search and an allocation per
        // edge (4 % of a poles solve).
        struct PairBridge
        {
            std::pair<int, int> clusters;
            ClusterBridge bridge;
        };
        std::vector<PairBridge> bridges;
        PeriodicCheck stop(ptc, 256);
        for (const auto e : boost::make_iterator_range(boost::edges(graph)))
        {
            if (stop.fired())
                return {};
            Vertex u = boost::source(e, graph);
            Vertex v = boost::target(e, graph);
            if (c.cluster[u] == Clustering::unreached || c.cluster[v] == Clustering::unreached ||
                c.cluster[u] == c.cluster[v])
                continue;
            if (c.cluster[u] > c.cluster[v])
                std::swap(u, v);
            bridges.push_back({{c.cluster[u], c.cluster[v]}, {u, v, c.distance[u] + graph[e].length + c.distance[v]}});
        }
        // Two stable counting sorts, by the second cluster and then by the
        // first: linear in the bridges and the clusters.
        const auto clusters = static_cast<std::size_t>(c.clusterCount());
        std::vector<PairBridge> sorted(bridges.size());
        std::vector<std::size_t> place(clusters + 1);
        for (const auto key : {&std::pair<int, int>::second, &std::pair<int, int>::first})
        {
            std::fill(place.begin(), place.end(), 0);
            for (const auto &x : bridges)
                ++place[static_cast<std::size_t>(x.clusters.*key) + 1];
            std::partial_sum(place.begin(), place.end(), place.begin());
            for (const auto &x : bridges)
                sorted[place[static_cast<std::size_t>(x.clusters.*key)]++] = x;
            bridges.swap(sorted);
        }
        std::vector<Connection> connections;
        for (std::size_t run = 0; run < bridges.size();)
        {
            std::size_t end = run + 1;
            while (end < bridges.size() && bridges[end].clusters == bridges[run].clusters)
                ++end;
            const auto [a, b] = bridges[run].clusters;
            Connection connection{a, b, bridges[run].bridge, bridges[run].bridge};
            for (std::size_t k = run + 1; k < end; ++k)
            {
                const auto &bridge = bridges[k].bridge;
                if (bridge.cost < connection.shortest.cost)
                    connection.shortest = bridge;
                if (bridge.cost > connection.longest.cost)
                    connection.longest = bridge;
            }
            connections.push_back(connection);
            // A pair of one bridge has no farther one.
            if (bridgeDistance && end - run > 1)
            {
                const ClusterBridge *farthest = nullptr;
                double far = -1.0;
                for (std::size_t k = run; k < end; ++k)
                {
                    const double d = bridgeDistance(connection.shortest, bridges[k].bridge);
                    if (d > far)
                    {
                        far = d;
                        farthest = &bridges[k].bridge;
                    }
                }
                auto same = [](const ClusterBridge &x, const ClusterBridge &y) { return x.u == y.u && x.v == y.v; };
                if (farthest != nullptr && !same(*farthest, connection.shortest) &&
                    !same(*farthest, connection.longest))
                    connections.push_back(Connection{a, b, connection.shortest, *farthest});
            }
            run = end;
        }
        return connections;
    }

    namespace
    {
        /// The vertices of the tree path from \p v up to its centroid, both counted.
        std::size_t chainLength(const Clustering &c, Vertex v)
        {
            std::size_t length = 1;
            for (; c.parent[v] != v; v = c.parent[v])
                ++length;
            return length;
        }

        /// Appends \p v, its parent, ... up to its centroid to \p path. The
        /// callers reserve the chains' room first: grown a vertex at a
        /// time, they made a fourteenth of a poles solve's allocations.
        void appendTowardsCentroid(const Clustering &c, Vertex v, std::vector<Vertex> &path)
        {
            path.push_back(v);
            for (; c.parent[v] != v; path.push_back(v))
                v = c.parent[v];
        }

        /// Appends \p v's centroid, ..., its parent, \p v to \p path.
        void appendFromCentroid(const Clustering &c, Vertex v, std::vector<Vertex> &path)
        {
            const auto first = static_cast<std::ptrdiff_t>(path.size());
            appendTowardsCentroid(c, v, path);
            std::reverse(path.begin() + first, path.end());
        }

        /// The last vertex the tree paths from the centroid to \p u and to \p v share.
        Vertex commonAncestor(const Clustering &c, Vertex u, Vertex v)
        {
            // A parent is strictly nearer the centroid, so the farther one climbs.
            while (u != v)
                if (c.distance[u] >= c.distance[v] && c.parent[u] != u)
                    u = c.parent[u];
                else
                    v = c.parent[v];
            return u;
        }

        /// The vertex of the tree path from \p from up to its ancestor \p top
        /// nearest halfway between them by tree distance.
        Vertex halfway(const Clustering &c, Vertex from, Vertex top)
        {
            const double middle = (c.distance[from] + c.distance[top]) / 2.0;
            while (from != top)
            {
                const Vertex up = c.parent[from];
                if (std::abs(c.distance[up] - middle) > std::abs(c.distance[from] - middle))
                    break;
                from = up;
            }
            return from;
        }
    } // namespace

    std::vector<ClusterCycle> widestCycles(const RoadmapGraph &graph, const Clustering &c,
                                           const VertexDistance &distance, std::size_t perCluster,
                                           const ompl::base::PlannerTerminationCondition &ptc)
    {
        // Each cluster's widest cycles so far, widest first, with their halfway vertices.
        struct Found
        {
            ClusterCycle cycle;
            Vertex halfU;
            Vertex halfV;
        };
        if (perCluster == 0)
            return {};
        std::vector<std::vector<Found>> best(c.clusterCount());
        PeriodicCheck stop(ptc, 64);
        for (const auto e : boost::make_iterator_range(boost::edges(graph)))
        {
            if (stop.fired())
                return {};
            const Vertex u = boost::source(e, graph);
            const Vertex v = boost::target(e, graph);
            const int k = c.cluster[u];
            if (k == Clustering::unreached || k != c.cluster[v] || c.parent[u] == v || c.parent[v] == u)
                continue;
            const Vertex top = commonAncestor(c, u, v);
            const double length = c.distance[u] + graph[e].length + c.distance[v] - 2.0 * c.distance[top];
            auto &kept = best[static_cast<std::size_t>(k)];
            // The two halfway vertices are at most half the cycle apart.
            if (kept.size() == perCluster && length / 2.0 <= kept.back().cycle.width)
                continue;
            const Vertex halfU = halfway(c, u, top);
            const Vertex halfV = halfway(c, v, top);
            const Found found{{k, u, v, length, distance(halfU, halfV)}, halfU, halfV};
            // No narrower than the narrowest kept, it would go last and out
            // again, and any cycle it stands beside is at least as wide.
            if (kept.size() == perCluster && found.cycle.width <= kept.back().cycle.width)
                continue;
            // Cycles whose branches pass near the same halfway points are one
            // cycle closed by edges side by side: the widest stands for them.
            const auto same = std::find_if(kept.begin(), kept.end(), [&](const Found &other) {
                const double apart = std::min(distance(halfU, other.halfU) + distance(halfV, other.halfV),
                                              distance(halfU, other.halfV) + distance(halfV, other.halfU));
                return apart < std::min(found.cycle.width, other.cycle.width) / 2.0;
            });
            if (same != kept.end())
            {
                if (same->cycle.width >= found.cycle.width)
                    continue;
                kept.erase(same);
            }
            kept.insert(std::upper_bound(kept.begin(), kept.end(), found,
                                         [](const Found &x, const Found &y) { return x.cycle.width > y.cycle.width; }),
                        found);
            if (kept.size() > perCluster)
                kept.pop_back();
        }
        std::vector<ClusterCycle> cycles;
        for (const auto &kept : best)
            for (const auto &found : kept)
                cycles.push_back(found.cycle);
        return cycles;
    }

    std::pair<std::vector<Vertex>, std::vector<Vertex>> cyclePaths(const Clustering &c, const ClusterCycle &cycle)
    {
        std::vector<Vertex> throughU;
        throughU.reserve(chainLength(c, cycle.u) + 1);
        appendFromCentroid(c, cycle.u, throughU);
        throughU.push_back(cycle.v);
        std::vector<Vertex> throughV;
        throughV.reserve(chainLength(c, cycle.v));
        appendFromCentroid(c, cycle.v, throughV);
        return {std::move(throughU), std::move(throughV)};
    }

    std::vector<Vertex> bridgePath(const Clustering &c, const ClusterBridge &bridge)
    {
        std::vector<Vertex> path;
        path.reserve(chainLength(c, bridge.u) + chainLength(c, bridge.v));
        appendFromCentroid(c, bridge.u, path);
        appendTowardsCentroid(c, bridge.v, path);
        return path;
    }
} // namespace ctopprm
