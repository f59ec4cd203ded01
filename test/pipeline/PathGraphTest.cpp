#include "pipeline/PathGraph.h"

#include "TestWorlds.h"

#include <gtest/gtest.h>

#include <tuple>

using namespace ctopprm;

namespace
{
    const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();

    //  Path graph, edge lengths in brackets; start 0, goal 1:
    //
    //        2
    //   [1] / \ [1]
    //      0   1          0-2-1: 2     0-3-1: 4     0-1: 5
    //   [2] \ / [2]       0-2-3-1: 1 + 1 + 2 = 4 (via 2-3 [1])
    //        3            0-3-2-1: 2 + 1 + 1 = 4
    //    and 0 --[5]-- 1
    PathGraph diamond()
    {
        PathGraph g;
        g.graph = PathGraph::Graph(4);
        g.start = 0;
        g.goal = 1;
        auto edge = [&](std::size_t a, std::size_t b, double length) {
            boost::add_edge(a, b, PathGraphEdge{nullptr, length}, g.graph);
        };
        edge(0, 2, 1);
        edge(2, 1, 1);
        edge(0, 3, 2);
        edge(3, 1, 2);
        edge(2, 3, 1);
        edge(0, 1, 5);
        return g;
    }

    /// A path graph whose edges have portals: start 0 and goal 1 at places
    /// 0 and 1 of a plane, each portal at one of the places.
    class PortalGraph
    {
    public:
        PortalGraph(std::size_t vertices, const std::vector<std::pair<double, double>> &places)
            : si_(test::planarWorld(20, 20, {})), places_(test::polyline(si_, places))
        {
            graph.graph = PathGraph::Graph(vertices);
            graph.start = 0;
            graph.goal = 1;
            graph.si = si_;
            graph.startState = places_.getState(0);
            graph.goalState = places_.getState(1);
        }

        /// An edge whose path is of \p length, with its portal at place \p portal.
        void addEdge(std::size_t a, std::size_t b, double length, unsigned int portal)
        {
            boost::add_edge(a, b,
                            PathGraphEdge{nullptr, length,
                                          std::make_shared<ompl::base::ScopedState<>>(si_->getStateSpace(),
                                                                                      places_.getState(portal))},
                            graph.graph);
        }

        PathGraph graph;

    private:
        ompl::base::SpaceInformationPtr si_;
        ompl::geometric::PathGeometric places_; ///< holds the query's states
    };

    std::multiset<std::vector<std::size_t>> routes(const std::vector<GraphPath> &paths)
    {
        std::multiset<std::vector<std::size_t>> r;
        for (const auto &p : paths)
            r.insert(p.vertices);
        return r;
    }
} // namespace

TEST(PathGraph, FindsEverySimplePathWithinTheBound)
{
    const auto paths = findGraphPaths(diamond(), 100.0, 1000, Revisits::none, never);
    const std::multiset<std::vector<std::size_t>> expected{{0, 2, 1}, {0, 3, 1}, {0, 1}, {0, 2, 3, 1}, {0, 3, 2, 1}};
    EXPECT_EQ(routes(paths), expected);
    for (const auto &p : paths)
        if (p.vertices == std::vector<std::size_t>{0, 2, 3, 1})
            EXPECT_DOUBLE_EQ(p.length, 4.0);
}

TEST(PathGraph, LengthBoundCountsTheFinalHop)
{
    // Bound 3.5: 0-2-1 (2) passes; 0-3-1 (4) fails only on its final hop; 0-1 (5) fails.
    const auto paths = findGraphPaths(diamond(), 3.5, 1000, Revisits::none, never);
    EXPECT_EQ(routes(paths), (std::multiset<std::vector<std::size_t>>{{0, 2, 1}}));
}

TEST(PathGraph, KeepsSearchingSiblingsAfterReachingTheGoal)
{
    // Reaching the goal from 2 must not end the search at 2's other neighbours.
    const auto paths = findGraphPaths(diamond(), 4.0, 1000, Revisits::none, never);
    EXPECT_EQ(routes(paths),
              (std::multiset<std::vector<std::size_t>>{{0, 2, 1}, {0, 3, 1}, {0, 2, 3, 1}, {0, 3, 2, 1}}));
}

TEST(PathGraph, SearchesFromTheGraphsOwnStartAndGoal)
{
    auto g = diamond();
    g.start = 2;
    g.goal = 3;
    // 2-3, 2-0-3, 2-1-3, 2-0-1-3, 2-1-0-3.
    EXPECT_EQ(routes(findGraphPaths(g, 100.0, 1000, Revisits::none, never)),
              (std::multiset<std::vector<std::size_t>>{{2, 3}, {2, 0, 3}, {2, 1, 3}, {2, 0, 1, 3}, {2, 1, 0, 3}}));
}

TEST(PathGraph, MeasuresAGraphWithPortalsThroughThem)
{
    //  start (0,0) - vertex 2 - goal (4,0); the edge paths detour through
    //  a far vertex (lengths 10 each), their portals lie on the straight line.
    PortalGraph g(3, {{0, 0}, {4, 0}, {1, 0}, {3, 0}});
    g.addEdge(0, 2, 10.0, 2);
    g.addEdge(2, 1, 10.0, 3);
    // Through the portals: 1 + 2 + 1 = 4, not 20.
    const auto paths = findGraphPaths(g.graph, 4.5, 10, Revisits::none, never);
    ASSERT_EQ(paths.size(), 1u);
    EXPECT_DOUBLE_EQ(paths[0].length, 4.0);
    EXPECT_TRUE(findGraphPaths(g.graph, 3.9, 10, Revisits::none, never).empty());
}

TEST(PathGraph, StopsAtTheRawPathLimit)
{
    EXPECT_EQ(findGraphPaths(diamond(), 100.0, 2, Revisits::none, never).size(), 2u);
}

TEST(PathGraph, AssemblesEdgePathsReversingThoseStoredBackwards)
{
    const auto si = test::planarWorld(10, 10, {});
    //  vertex 0 (1,1) -- vertex 2 (5,1) -- vertex 1 (5,5); the edge paths
    //  are stored from the lower vertex index to the higher.
    PathGraph g;
    g.graph = PathGraph::Graph(3);
    g.start = 0;
    g.goal = 1;
    auto p02 = std::make_shared<ompl::geometric::PathGeometric>(test::polyline(si, {{1, 1}, {3, 0.5}, {5, 1}}));
    auto p12 = std::make_shared<ompl::geometric::PathGeometric>(test::polyline(si, {{5, 5}, {5, 1}}));
    boost::add_edge(0, 2, PathGraphEdge{p02, p02->length()}, g.graph);
    boost::add_edge(1, 2, PathGraphEdge{p12, p12->length()}, g.graph);
    const auto raw = assemblePaths(si, g, {GraphPath{{0, 2, 1}, 0.0}, GraphPath{{1, 2, 0}, 0.0}});
    ASSERT_EQ(raw.size(), 2u);
    const auto &path = raw.paths()[0];
    ASSERT_EQ(path.getStateCount(), 4u);
    EXPECT_EQ(test::xy(path.getState(0)), std::make_pair(1.0, 1.0));
    EXPECT_EQ(test::xy(path.getState(1)), std::make_pair(3.0, 0.5));
    EXPECT_EQ(test::xy(path.getState(2)), std::make_pair(5.0, 1.0));
    EXPECT_EQ(test::xy(path.getState(3)), std::make_pair(5.0, 5.0));
    // Views: the edges' own states, not copies.
    EXPECT_EQ(path.getState(1), p02->getState(1));
    const auto &back = raw.paths()[1];
    ASSERT_EQ(back.getStateCount(), 4u);
    EXPECT_EQ(test::xy(back.getState(0)), std::make_pair(5.0, 5.0));
    EXPECT_EQ(test::xy(back.getState(3)), std::make_pair(1.0, 1.0));
}

TEST(PathGraph, RefusesAGraphWithoutItsStartAndGoal)
{
    const PathGraph empty;
    EXPECT_THROW(findGraphPaths(empty, 10.0, 10, Revisits::none, ompl::base::plannerNonTerminatingCondition()),
                 std::invalid_argument);
}

TEST(PathGraph, PassesOneVertexTwiceOnlyWhenAskedAndAfterTheSimplePaths)
{
    //  start 0 - hub 2 - goal 1, and a loop 2 - 3 - 4 - 2 (unit edges): the
    //  only simple path is 0-2-1; 0-2-3-4-2-1 and 0-2-4-3-2-1 pass the hub
    //  twice through four different edges.
    PathGraph g;
    g.graph = PathGraph::Graph(5);
    g.start = 0;
    g.goal = 1;
    for (const auto &[a, b] : std::vector<std::pair<std::size_t, std::size_t>>{{0, 2}, {2, 1}, {2, 3}, {3, 4}, {4, 2}})
        boost::add_edge(a, b, PathGraphEdge{nullptr, 1.0}, g.graph);
    EXPECT_EQ(routes(findGraphPaths(g, 100.0, 1000, Revisits::none, never)),
              (std::multiset<std::vector<std::size_t>>{{0, 2, 1}}));
    // Both loops, after the simple path.
    const auto once = findGraphPaths(g, 100.0, 1000, Revisits::one, never);
    ASSERT_EQ(once.size(), 3u);
    EXPECT_EQ(once[0].vertices, (std::vector<std::size_t>{0, 2, 1}));
    EXPECT_EQ(routes(once),
              (std::multiset<std::vector<std::size_t>>{{0, 2, 1}, {0, 2, 3, 4, 2, 1}, {0, 2, 4, 3, 2, 1}}));
    for (std::size_t i = 1; i < once.size(); ++i)
    {
        EXPECT_EQ(once[i].vertices[1], 2u);
        EXPECT_EQ(once[i].vertices[4], 2u);
        EXPECT_DOUBLE_EQ(once[i].length, 5.0);
    }
    // The cap counts both phases: the simple path and one loop.
    const auto capped = findGraphPaths(g, 100.0, 2, Revisits::one, never);
    ASSERT_EQ(capped.size(), 2u);
    EXPECT_EQ(capped[0].vertices, (std::vector<std::size_t>{0, 2, 1}));
    EXPECT_EQ(capped[1].vertices.size(), 6u);
    // Within the bound only.
    EXPECT_EQ(findGraphPaths(g, 4.9, 1000, Revisits::one, never).size(), 1u);
}

TEST(PathGraph, ReturnsThePathsShortestFirstSoACapKeepsTheShortest)
{
    //  The diamond with its long direct edge 0-1 [5] first among the start's
    //  edges: a depth-first search would return 0-1 first.
    PathGraph g;
    g.graph = PathGraph::Graph(4);
    g.start = 0;
    g.goal = 1;
    for (const auto &[a, b, length] : std::vector<std::tuple<std::size_t, std::size_t, double>>{
             {0, 1, 5}, {0, 3, 2}, {3, 1, 2}, {0, 2, 1}, {2, 1, 1}, {2, 3, 1}})
        boost::add_edge(a, b, PathGraphEdge{nullptr, length}, g.graph);
    const auto all = findGraphPaths(g, 100.0, 1000, Revisits::none, never);
    ASSERT_EQ(all.size(), 5u);
    for (std::size_t i = 1; i < all.size(); ++i)
        EXPECT_LE(all[i - 1].length, all[i].length);
    const auto one = findGraphPaths(g, 100.0, 1, Revisits::none, never);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].vertices, (std::vector<std::size_t>{0, 2, 1}));
    EXPECT_DOUBLE_EQ(one[0].length, 2.0);
}

TEST(PathGraph, ReachesTheGoalPastManyBranchesAwayFromIt)
{
    //  Twelve dead ends one metre behind the start (portals at x = -1) and
    //  one way to the goal through vertex 2 (portals at x = 3 and x = 6,
    //  the goal at x = 8). Asked for one path, the search keeps 8 partial
    //  paths: ordered by their length alone, the dead ends (1 m) crowd out
    //  the way to the goal (3 m); with the distance still to go they do not.
    PortalGraph g(15, {{0, 0}, {8, 0}, {3, 0}, {6, 0}, {-1, 0}});
    g.addEdge(0, 2, 3.0, 2);
    g.addEdge(2, 1, 5.0, 3);
    for (std::size_t deadEnd = 3; deadEnd < 15; ++deadEnd)
        g.addEdge(0, deadEnd, 1.0, 4);
    const auto paths = findGraphPaths(g.graph, 100.0, 1, Revisits::none, never);
    ASSERT_EQ(paths.size(), 1u);
    EXPECT_EQ(paths[0].vertices, (std::vector<std::size_t>{0, 2, 1}));
    EXPECT_DOUBLE_EQ(paths[0].length, 8.0);
}
