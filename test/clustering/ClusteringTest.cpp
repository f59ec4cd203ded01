#include "clustering/Clustering.h"

#include "TestWorlds.h"

#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include <map>

#include <set>

#include <tuple>

#include <random>

using namespace ctopprm;

namespace
{
    RoadmapGraph randomGraph(std::size_t n, std::size_t edges, unsigned int seed)
    {
        std::mt19937 rng(seed);
        std::uniform_int_distribution<std::size_t> pick(0, n - 1);
        std::uniform_real_distribution<double> weight(0.1, 2.0);
        RoadmapGraph g(n);
        for (std::size_t i = 0; i < edges; ++i)
        {
            const auto u = pick(rng);
            const auto v = pick(rng);
            if (u != v)
                boost::add_edge(u, v, RoadmapEdge{weight(rng)}, g);
        }
        return g;
    }

    std::vector<double> distancesFrom(const RoadmapGraph &g, Vertex source)
    {
        std::vector<double> d(boost::num_vertices(g));
        boost::dijkstra_shortest_paths(g, source,
                                       boost::distance_map(d.data()).weight_map(boost::get(&RoadmapEdge::length, g)));
        return d;
    }

    /// Brute force: each vertex's nearest centroid from one Dijkstra per centroid.
    void expectNearestCentroid(const RoadmapGraph &g, const Clustering &c)
    {
        std::vector<std::vector<double>> from;
        for (Vertex centroid : c.centroids)
            from.push_back(distancesFrom(g, centroid));
        for (Vertex v = 0; v < boost::num_vertices(g); ++v)
        {
            double best = std::numeric_limits<double>::max();
            for (const auto &d : from)
                best = std::min(best, d[v]);
            if (best == std::numeric_limits<double>::max())
            {
                EXPECT_EQ(c.cluster[v], Clustering::unreached);
                continue;
            }
            ASSERT_NE(c.cluster[v], Clustering::unreached) << "vertex " << v;
            EXPECT_NEAR(c.distance[v], best, 1e-9) << "vertex " << v;
            EXPECT_NEAR(from[static_cast<std::size_t>(c.cluster[v])][v], best, 1e-9) << "vertex " << v;
        }
    }
} // namespace

TEST(Clustering, AssignsEachVertexToNearestCentroid)
{
    for (unsigned int seed = 1; seed <= 5; ++seed)
    {
        const auto g = randomGraph(200, 600, seed);
        const auto c = clusterRoadmap(g, {0, 1, 57, 123}, ompl::base::plannerNonTerminatingCondition());
        expectNearestCentroid(g, c);
    }
}

TEST(Clustering, IncrementalCentroidMatchesFullRecomputation)
{
    for (unsigned int seed = 1; seed <= 5; ++seed)
    {
        const auto g = randomGraph(300, 900, seed);
        auto incremental = clusterRoadmap(g, {0, 1}, ompl::base::plannerNonTerminatingCondition());
        addCentroid(g, incremental, 42, ompl::base::plannerNonTerminatingCondition());
        addCentroid(g, incremental, 7, ompl::base::plannerNonTerminatingCondition());
        const auto full = clusterRoadmap(g, {0, 1, 42, 7}, ompl::base::plannerNonTerminatingCondition());
        EXPECT_EQ(incremental.cluster, full.cluster);
        for (Vertex v = 0; v < boost::num_vertices(g); ++v)
            EXPECT_DOUBLE_EQ(incremental.distance[v], full.distance[v]);
        expectNearestCentroid(g, incremental);
    }
}

//  A ring of six vertices, centroids 0 and 3; edge lengths on the edges:
//
//        1 --1-- 2
//       /         \
//      1           1
//     /             \
//    0               3
//     \             /
//      1           4
//       \         /
//        5 --4-- 4
//
//  The upper way is the shortest connection, the lower way the longest.
namespace
{
    /// The ring above, with \p extra more vertices (no edges) after its six.
    RoadmapGraph ring(std::size_t extra)
    {
        RoadmapGraph g(6 + extra);
        for (const auto &[u, v, w] : std::vector<std::tuple<Vertex, Vertex, double>>{
                 {0, 1, 1}, {1, 2, 1}, {2, 3, 1}, {0, 5, 1}, {5, 4, 4}, {4, 3, 4}})
            boost::add_edge(u, v, RoadmapEdge{w}, g);
        return g;
    }
} // namespace

TEST(Clustering, FindsShortestAndLongestConnectionBetweenTwoClusters)
{
    const auto g = ring(0);
    const auto c = clusterRoadmap(g, {0, 3}, ompl::base::plannerNonTerminatingCondition());
    // Distances from {0, 3}: 1:1 (c0), 2:1 (c1), 5:1 (c0), 4:4 (c1, via 3).
    EXPECT_EQ(c.cluster, (std::vector<int>{0, 0, 1, 1, 1, 0}));
    const auto connections = findConnections(g, c, ompl::base::plannerNonTerminatingCondition());
    ASSERT_EQ(connections.size(), 1u);
    const auto &k = connections.front();
    EXPECT_EQ(k.a, 0);
    EXPECT_EQ(k.b, 1);
    // Upper bridge 1-2: 1 + 1 + 1 = 3. Lower bridge 5-4: 1 + 4 + 4 = 9.
    EXPECT_DOUBLE_EQ(k.shortest.cost, 3.0);
    EXPECT_EQ(k.shortest.u, 1u);
    EXPECT_EQ(k.shortest.v, 2u);
    EXPECT_DOUBLE_EQ(k.longest.cost, 9.0);
    EXPECT_EQ(k.longest.u, 5u);
    EXPECT_EQ(k.longest.v, 4u);
    EXPECT_EQ(bridgePath(c, k.shortest), (std::vector<Vertex>{0, 1, 2, 3}));
    EXPECT_EQ(bridgePath(c, k.longest), (std::vector<Vertex>{0, 5, 4, 3}));
}

TEST(Clustering, LeavesUnreachableVerticesOutOfEveryCluster)
{
    RoadmapGraph g(4);
    boost::add_edge(0, 1, RoadmapEdge{1.0}, g);
    const auto c = clusterRoadmap(g, {0}, ompl::base::plannerNonTerminatingCondition());
    EXPECT_EQ(c.cluster, (std::vector<int>{0, 0, Clustering::unreached, Clustering::unreached}));
    EXPECT_TRUE(findConnections(g, c, ompl::base::plannerNonTerminatingCondition()).empty());
}

//  One cluster round a ring: centroid 0, tree 0-1-2-3 and 0-5-4, and the
//  edge 3-4 that the tree does not use closes the ring; 1-6 is a spur.
//
//        1 --1-- 2
//    1  /         \ 1
//      0    [ ]    3        edge lengths in brackets where not 1
//    1  \         / [2]
//        5 --1-- 4
TEST(Clustering, FindsTheCycleOfEachCluster)
{
    RoadmapGraph g(7);
    auto edge = [&](Vertex u, Vertex v, double w) { boost::add_edge(u, v, RoadmapEdge{w}, g); };
    edge(0, 1, 1);
    edge(1, 2, 1);
    edge(2, 3, 1);
    edge(0, 5, 1);
    edge(5, 4, 1);
    edge(4, 3, 2);
    edge(1, 6, 1);
    const auto c = clusterRoadmap(g, {0}, ompl::base::plannerNonTerminatingCondition());
    // Halfway along both branches are 1 and 5, whichever way the tree reaches 3.
    const auto distance = [](Vertex x, Vertex y) {
        const std::set<Vertex> ends{x, y};
        return ends == std::set<Vertex>{1, 5} ? 2.0 : 100.0;
    };
    const auto cycles = widestCycles(g, c, distance, 1, ompl::base::plannerNonTerminatingCondition());
    ASSERT_EQ(cycles.size(), 1u);
    EXPECT_EQ(cycles[0].cluster, 0);
    // The ring: 1 + 1 + 1 + 2 + 1 + 1 = 7.
    EXPECT_DOUBLE_EQ(cycles[0].length, 7.0);
    EXPECT_DOUBLE_EQ(cycles[0].width, 2.0);
    const auto [first, second] = cyclePaths(c, cycles[0]);
    EXPECT_EQ(first.front(), 0u);
    EXPECT_EQ(second.front(), 0u);
    EXPECT_EQ(first.back(), second.back());
    EXPECT_NE(first, second);
}

//  Centroid 0 at the origin with two cycles: a long thin one along the x
//  axis (branches a1..a4 at y = 0.1 and b1..b4 at y = -0.1, closed by
//  a4-b4) and a shorter wide one to the left (c1 (-1, 1), c2 (-2, 1) and
//  d1 (-1, -1), d2 (-2, -1), closed by c2-d2). Edge lengths are the
//  distances between the points.
TEST(Clustering, TakesTheWidestCycleNotTheLongest)
{
    const std::vector<std::pair<double, double>> at{{0, 0},    {1, 0.1},  {2, 0.1},  {3, 0.1},  {4, 0.1},
                                                    {1, -0.1}, {2, -0.1}, {3, -0.1}, {4, -0.1}, {-1, 1},
                                                    {-2, 1},   {-1, -1},  {-2, -1}};
    const auto distance = [&](Vertex x, Vertex y) {
        return std::hypot(at[x].first - at[y].first, at[x].second - at[y].second);
    };
    RoadmapGraph g(at.size());
    auto edge = [&](Vertex u, Vertex v) { boost::add_edge(u, v, RoadmapEdge{distance(u, v)}, g); };
    for (const auto &chain :
         std::vector<std::vector<Vertex>>{{0, 1, 2, 3, 4}, {0, 5, 6, 7, 8}, {0, 9, 10}, {0, 11, 12}})
        for (std::size_t i = 0; i + 1 < chain.size(); ++i)
            edge(chain[i], chain[i + 1]);
    edge(4, 8);
    edge(10, 12);
    const auto c = clusterRoadmap(g, {0}, ompl::base::plannerNonTerminatingCondition());
    const auto cycles = widestCycles(g, c, distance, 1, ompl::base::plannerNonTerminatingCondition());
    ASSERT_EQ(cycles.size(), 1u);
    // The thin cycle is 8.2 long and 0.2 wide (a2 to b2); the wide one 6.8 long and 2 wide (c1 to d1).
    EXPECT_EQ(std::set<Vertex>({cycles[0].u, cycles[0].v}), std::set<Vertex>({10, 12}));
    EXPECT_NEAR(cycles[0].width, 2.0, 1e-12);
    EXPECT_NEAR(cycles[0].length, 2 * (std::sqrt(2.0) + 1) + 2, 1e-12);
    // Two a cluster: the thin one second.
    const auto two = widestCycles(g, c, distance, 2, ompl::base::plannerNonTerminatingCondition());
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(std::set<Vertex>({two[0].u, two[0].v}), std::set<Vertex>({10, 12}));
    EXPECT_EQ(std::set<Vertex>({two[1].u, two[1].v}), std::set<Vertex>({4, 8}));
    EXPECT_NEAR(two[1].width, 0.2, 1e-12);
}

TEST(Clustering, ATreeHasNoCycle)
{
    RoadmapGraph g(4);
    boost::add_edge(0, 1, RoadmapEdge{1.0}, g);
    boost::add_edge(1, 2, RoadmapEdge{1.0}, g);
    boost::add_edge(2, 3, RoadmapEdge{1.0}, g);
    // An edge between two clusters closes no cycle inside either.
    EXPECT_TRUE(widestCycles(
                    g, clusterRoadmap(g, {0, 3}, ompl::base::plannerNonTerminatingCondition()),
                    [](Vertex, Vertex) { return 1.0; }, 3, ompl::base::plannerNonTerminatingCondition())
                    .empty());
}

//  Two clusters that touch through three bridges: 1-2 (cost 3), 6-7 (cost 4),
//  5-4 (cost 9). P_min is 1-2 and P_max 5-4; the bridge farthest from P_min
//  by the distance given is 6-7, so the pair is listed again with it.
TEST(Clustering, ListsAPairAgainWithItsBridgeFarthestFromPMin)
{
    auto g = ring(2);
    boost::add_edge(0, 6, RoadmapEdge{1.5}, g);
    boost::add_edge(6, 7, RoadmapEdge{1.0}, g);
    boost::add_edge(7, 3, RoadmapEdge{1.5}, g);
    const auto c = clusterRoadmap(g, {0, 3}, ompl::base::plannerNonTerminatingCondition());
    // Far means: the bridge's cluster-0 end is 6.
    const BridgeDistance distance = [](const ClusterBridge &, const ClusterBridge &b) { return b.u == 6 ? 1.0 : 0.0; };
    const auto connections = findConnections(g, c, ompl::base::plannerNonTerminatingCondition(), distance);
    ASSERT_EQ(connections.size(), 2u);
    EXPECT_EQ(connections[0].longest.u, 5u);
    EXPECT_EQ(connections[1].shortest.u, 1u);
    EXPECT_EQ(connections[1].longest.u, 6u);
    EXPECT_DOUBLE_EQ(connections[1].longest.cost, 4.0);
    // Without a distance, one entry per pair.
    EXPECT_EQ(findConnections(g, c, ompl::base::plannerNonTerminatingCondition()).size(), 1u);
}

TEST(Clustering, ListsEachTouchingPairOnceInOrderWithItsFirstCheapestAndDearestBridge)
{
    for (unsigned int seed = 1; seed <= 20; ++seed)
    {
        const auto g = randomGraph(60, 150, seed);
        const auto c = clusterRoadmap(g, {0, 10, 20, 30, 40, 50}, ompl::base::plannerNonTerminatingCondition());
        // Brute force: every bridge of every pair, in edge order.
        std::map<std::pair<int, int>, std::vector<ClusterBridge>> bridges;
        for (const auto e : boost::make_iterator_range(boost::edges(g)))
        {
            Vertex u = boost::source(e, g);
            Vertex v = boost::target(e, g);
            if (c.cluster[u] == Clustering::unreached || c.cluster[v] == Clustering::unreached ||
                c.cluster[u] == c.cluster[v])
                continue;
            if (c.cluster[u] > c.cluster[v])
                std::swap(u, v);
            bridges[{c.cluster[u], c.cluster[v]}].push_back({u, v, c.distance[u] + g[e].length + c.distance[v]});
        }
        const auto connections = findConnections(g, c, ompl::base::plannerNonTerminatingCondition());
        ASSERT_EQ(connections.size(), bridges.size()) << "seed " << seed;
        std::size_t k = 0;
        for (const auto &[pair, list] : bridges)
        {
            const auto &connection = connections[k++];
            EXPECT_EQ(std::make_pair(connection.a, connection.b), pair) << "seed " << seed;
            // The first of equal costs in edge order.
            auto cheaper = [](const ClusterBridge &x, const ClusterBridge &y) { return x.cost < y.cost; };
            const auto &shortest = *std::min_element(list.begin(), list.end(), cheaper);
            const auto &longest = *std::max_element(list.begin(), list.end(), cheaper);
            EXPECT_EQ(std::make_tuple(connection.shortest.u, connection.shortest.v),
                      std::make_tuple(shortest.u, shortest.v))
                << "seed " << seed;
            EXPECT_EQ(std::make_tuple(connection.longest.u, connection.longest.v),
                      std::make_tuple(longest.u, longest.v))
                << "seed " << seed;
        }
    }
}

TEST(Clustering, StopsWhenTheTimeIsUpLeavingVerticesUnreached)
{
    const auto g = randomGraph(3000, 9000, 1);
    const auto unreached = [](const Clustering &c) {
        return std::count(c.cluster.begin(), c.cluster.end(), Clustering::unreached);
    };
    const auto full = clusterRoadmap(g, {0, 1}, ompl::base::plannerNonTerminatingCondition());
    const auto stopped = clusterRoadmap(g, {0, 1}, ompl::base::PlannerTerminationCondition([] { return true; }));
    // A random graph of 3,000 vertices and 9,000 edges leaves a few isolated.
    EXPECT_LT(unreached(full), 100);
    EXPECT_GT(unreached(stopped), 1000);
}
