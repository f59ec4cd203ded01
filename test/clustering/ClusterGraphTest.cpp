#include "clustering/ClusterGraph.h"

#include "DiamondRoadmap.h"
#include "clustering/ConnectionPaths.h"

#include <gtest/gtest.h>

using namespace ctopprm;

TEST(ClusterGraph, JoinsTouchingClustersByTheirShortestConnection)
{
    const auto never = ompl::base::plannerNonTerminatingCondition();
    test::DiamondRoadmap w;
    const auto clustering = clusterRoadmap(w.roadmap->graph(), {w.roadmap->start(), w.roadmap->goal()},
                                           ompl::base::plannerNonTerminatingCondition());
    PlannerStatistics statistics;
    ConnectionPaths paths(*w.roadmap, 0.05, statistics);
    const auto graph =
        buildClusterGraph(*w.roadmap, clustering, findConnections(w.roadmap->graph(), clustering, never), paths, never);
    ASSERT_EQ(boost::num_vertices(graph.graph), 2u);
    ASSERT_EQ(boost::num_edges(graph.graph), 1u);
    EXPECT_EQ(graph.start, 0u);
    EXPECT_EQ(graph.goal, 1u);
    const auto &edge = graph.graph[*boost::edges(graph.graph).first];
    EXPECT_DOUBLE_EQ(edge.length, edge.path->length());
    // P_min goes over the block: every interior state lies above it.
    for (unsigned int i = 1; i + 1 < edge.path->getStateCount(); ++i)
        EXPECT_GE(test::xy(edge.path->getState(i)).second, 4.0);
    EXPECT_EQ(statistics[Statistic::uvdChecks], 0.0) << "the graph needs no UVD check";
}

TEST(ClusterGraph, StartAndGoalAreTheClustersOfTheRoadmapsStartAndGoal)
{
    const auto never = ompl::base::plannerNonTerminatingCondition();
    test::DiamondRoadmap w;
    // Seeded goal first, so the goal's cluster is 0.
    const auto clustering = clusterRoadmap(w.roadmap->graph(), {w.roadmap->goal(), w.roadmap->start()},
                                           ompl::base::plannerNonTerminatingCondition());
    PlannerStatistics statistics;
    ConnectionPaths paths(*w.roadmap, 0.05, statistics);
    const auto graph =
        buildClusterGraph(*w.roadmap, clustering, findConnections(w.roadmap->graph(), clustering, never), paths, never);
    EXPECT_EQ(graph.start, 1u);
    EXPECT_EQ(graph.goal, 0u);
}
