#include "PathSearch.h"

#include "TestWorlds.h"

#include <gtest/gtest.h>

using namespace ctopprm;

namespace
{
    const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();

    //  Cluster graph, edge lengths in brackets; start 0, goal 1:
    //
    //        2
    //   [1] / \ [1]
    //      0   1          0-2-1: 2     0-3-1: 4     0-1: 5
    //   [2] \ / [2]       0-2-3-1: 1 + 1 + 2 = 4 (via 2-3 [1])
    //        3            0-3-2-1: 2 + 1 + 1 = 4
    //    and 0 --[5]-- 1
    ClusterGraph diamond()
    {
        ClusterGraph g(4);
        auto edge = [&](std::size_t a, std::size_t b, double length) {
            boost::add_edge(a, b, ClusterGraphEdge{nullptr, length}, g);
        };
        edge(0, 2, 1);
        edge(2, 1, 1);
        edge(0, 3, 2);
        edge(3, 1, 2);
        edge(2, 3, 1);
        edge(0, 1, 5);
        return g;
    }

    std::multiset<std::vector<std::size_t>> routes(const std::vector<ClusterPath> &paths)
    {
        std::multiset<std::vector<std::size_t>> r;
        for (const auto &p : paths)
            r.insert(p.clusters);
        return r;
    }
} // namespace

TEST(PathSearch, FindsEverySimplePathWithinTheBound)
{
    const auto paths = findClusterPaths(diamond(), 0, 1, 100.0, 1000, never);
    const std::multiset<std::vector<std::size_t>> expected{{0, 2, 1}, {0, 3, 1}, {0, 1}, {0, 2, 3, 1}, {0, 3, 2, 1}};
    EXPECT_EQ(routes(paths), expected);
    for (const auto &p : paths)
        if (p.clusters == std::vector<std::size_t>{0, 2, 3, 1})
            EXPECT_DOUBLE_EQ(p.length, 4.0);
}

TEST(PathSearch, LengthBoundCountsTheFinalHop)
{
    // Bound 3.5: 0-2-1 (2) passes; 0-3-1 (4) fails only on its final hop; 0-1 (5) fails.
    const auto paths = findClusterPaths(diamond(), 0, 1, 3.5, 1000, never);
    EXPECT_EQ(routes(paths), (std::multiset<std::vector<std::size_t>>{{0, 2, 1}}));
}

TEST(PathSearch, KeepsSearchingSiblingsAfterReachingTheGoal)
{
    // Reaching the goal from 2 must not end the search at 2's other neighbours.
    const auto paths = findClusterPaths(diamond(), 0, 1, 4.0, 1000, never);
    EXPECT_EQ(routes(paths),
              (std::multiset<std::vector<std::size_t>>{{0, 2, 1}, {0, 3, 1}, {0, 2, 3, 1}, {0, 3, 2, 1}}));
}

TEST(PathSearch, StopsAtTheRawPathLimit)
{
    EXPECT_EQ(findClusterPaths(diamond(), 0, 1, 100.0, 2, never).size(), 2u);
}

TEST(PathSearch, AssemblesConnectionPathsAcrossCentroids)
{
    const auto si = test::planarWorld(10, 10, {});
    //  centroid 0 (1,1) -- cluster 2 centroid (5,1) -- centroid 1 (5,5); the
    //  edge paths are stored from the lower cluster id to the higher.
    ClusterGraph g(3);
    auto p02 = std::make_shared<ompl::geometric::PathGeometric>(test::polyline(si, {{1, 1}, {3, 0.5}, {5, 1}}));
    auto p12 = std::make_shared<ompl::geometric::PathGeometric>(test::polyline(si, {{5, 5}, {5, 1}}));
    boost::add_edge(0, 2, ClusterGraphEdge{p02, p02->length()}, g);
    boost::add_edge(1, 2, ClusterGraphEdge{p12, p12->length()}, g);
    const auto path = assemblePath(si, g, ClusterPath{{0, 2, 1}, 0.0});
    ASSERT_EQ(path.getStateCount(), 4u);
    EXPECT_EQ(test::xy(path.getState(0)), std::make_pair(1.0, 1.0));
    EXPECT_EQ(test::xy(path.getState(2)), std::make_pair(5.0, 1.0));
    EXPECT_EQ(test::xy(path.getState(3)), std::make_pair(5.0, 5.0));
}
