#include "pipeline/PlannerDataExport.h"

#include "TestWorlds.h"

#include <boost/graph/adjacency_list.hpp>

#include <gtest/gtest.h>

using namespace ctopprm;

TEST(PlannerDataExport, KeepsIndicesTagsAndTheNamedStartAndGoal)
{
    const auto si = test::planarWorld(5, 5, {});
    const auto states = test::polyline(si, {{1, 1}, {2, 1}, {2, 3}});
    using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
    Graph g(3);
    boost::add_edge(0, 1, g);
    boost::add_edge(1, 2, g);
    ompl::base::PlannerData data(si);
    addToPlannerData(
        g, 2, 0, data, [&](std::size_t v) { return states.getState(static_cast<unsigned int>(v)); },
        [](std::size_t v) { return static_cast<int>(10 * v); }, [](Graph::edge_descriptor) { return 1.5; });
    ASSERT_EQ(data.numVertices(), 3u);
    EXPECT_EQ(data.numEdges(), 4u) << "each edge both ways";
    ASSERT_EQ(data.numStartVertices(), 1u);
    ASSERT_EQ(data.numGoalVertices(), 1u);
    EXPECT_EQ(data.getStartIndex(0), 2u);
    EXPECT_EQ(data.getGoalIndex(0), 0u);
    for (unsigned int v = 0; v < 3; ++v)
    {
        EXPECT_EQ(data.getVertex(v).getTag(), static_cast<int>(10 * v));
        EXPECT_EQ(test::xy(data.getVertex(v).getState()), test::xy(states.getState(v)));
    }
    ompl::base::Cost cost;
    ASSERT_TRUE(data.getEdgeWeight(2, 1, &cost));
    EXPECT_DOUBLE_EQ(cost.value(), 1.5);
    EXPECT_TRUE(data.edgeExists(1, 0));
    EXPECT_FALSE(data.edgeExists(0, 2));
}
