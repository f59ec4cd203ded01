#include "comparison/VisibilityRules.h"

#include "TestWorlds.h"

#include <gtest/gtest.h>

using namespace ctopprm;

namespace
{
    const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();

    //  y
    //  6 +------------------------------+
    //    |          a   b   c           |   a (5, 5.5), b (5, 5), c (5, 4.9): over the block
    //  4 |        +-------------+       |
    //    S        |      X      |       G   start and goal guards do not see each other
    //  2 |        +-------------+       |
    //    |              d               |   d (5, 1): under the block
    //  0 +------------------------------+ x
    //    0        3             7      10
    struct BlockWorld
    {
        ompl::base::SpaceInformationPtr si = test::planarWorld(10, 6, {{3, 2, 7, 4}});
        ompl::geometric::PathGeometric points =
            test::polyline(si, {{0.5, 3}, {9.5, 3}, {5, 5.5}, {5, 5}, {5, 4.9}, {5, 1}, {1, 0.5}});
        const ompl::base::State *at(unsigned int i) const { return points.getState(i); }
        PlannerStatistics statistics;
    };
} // namespace

TEST(VisibilityRules, RaptorKeepsTheShorterOfTwoEquivalentConnectors)
{
    BlockWorld w;
    VisibilityGraph graph(w.si, w.at(0), w.at(1));
    EXPECT_EQ(insertRaptorSample(graph, w.at(3), 0.05, never, w.statistics), Insertion::Connector);
    EXPECT_EQ(insertRaptorSample(graph, w.at(2), 0.05, never, w.statistics), Insertion::Dropped); // same class, longer
    EXPECT_EQ(insertRaptorSample(graph, w.at(4), 0.05, never, w.statistics),
              Insertion::Replaced); // same class, shorter
    ASSERT_EQ(boost::num_vertices(graph.graph()), 3u);
    EXPECT_EQ(test::xy(graph.state(2)), std::make_pair(5.0, 4.9));
    EXPECT_EQ(insertRaptorSample(graph, w.at(5), 0.05, never, w.statistics), Insertion::Connector); // the other class
    EXPECT_EQ(insertRaptorSample(graph, w.at(6), 0.05, never, w.statistics), Insertion::Dropped); // sees the start only
    EXPECT_EQ(boost::num_vertices(graph.graph()), 4u);
    EXPECT_EQ(boost::num_edges(graph.graph()), 4u);
    EXPECT_TRUE(graph.connectsQuery());
    // Samples 2, 4 and 5 were each compared with the one connector there was.
    EXPECT_EQ(w.statistics[Statistic::uvdChecks], 3.0);
}

TEST(VisibilityRules, ASampleWhoseCheckWasCutShortIsDropped)
{
    BlockWorld w;
    VisibilityGraph graph(w.si, w.at(0), w.at(1));
    EXPECT_EQ(insertRaptorSample(graph, w.at(3), 0.05, never, w.statistics), Insertion::Connector);
    // The UVD check against that connector cannot finish: no replacement on an unknown answer.
    const ompl::base::PlannerTerminationCondition stop([] { return true; });
    EXPECT_EQ(insertRaptorSample(graph, w.at(4), 0.05, stop, w.statistics), Insertion::Dropped);
    EXPECT_EQ(test::xy(graph.state(2)), std::make_pair(5.0, 5.0));
}

TEST(VisibilityRules, VisibilityPRMConnectsComponentsOnce)
{
    BlockWorld w;
    VisibilityGraph graph(w.si, w.at(0), w.at(1));
    EXPECT_FALSE(graph.connectsQuery());
    EXPECT_EQ(insertVisibilitySample(graph, w.at(3)), Insertion::Connector);
    EXPECT_TRUE(graph.connectsQuery());
    // Seeing both guards of one component is no reason to add anything.
    EXPECT_EQ(insertVisibilitySample(graph, w.at(5)), Insertion::Dropped);
    EXPECT_EQ(graph.guardCount(), 2u);
}

TEST(VisibilityRules, PathDeformationAddsACycleOnlyForANonDeformablePath)
{
    BlockWorld w;
    VisibilityGraph graph(w.si, w.at(0), w.at(1));
    insertVisibilitySample(graph, w.at(3));
    EXPECT_EQ(insertUsefulCycleSample(graph, w.at(2), 0.05, never, w.statistics),
              Insertion::Dropped); // over, like the connector
    EXPECT_EQ(insertUsefulCycleSample(graph, w.at(5), 0.05, never, w.statistics),
              Insertion::Connector); // under: a useful cycle
    EXPECT_EQ(insertUsefulCycleSample(graph, w.at(4), 0.05, never, w.statistics), Insertion::Dropped);
    EXPECT_EQ(boost::num_vertices(graph.graph()), 4u);
}
