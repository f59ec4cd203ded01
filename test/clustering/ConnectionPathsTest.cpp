#include "clustering/ConnectionPaths.h"

#include "DiamondRoadmap.h"
#include "pipeline/CheckCounts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace ctopprm;

namespace
{
    const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();

    /// The diamond roadmap clustered from its start and goal, and its connection paths.
    struct Clustered
    {
        test::DiamondRoadmap w;
        Clustering clustering = clusterRoadmap(w.roadmap->graph(), {w.roadmap->start(), w.roadmap->goal()},
                                               ompl::base::plannerNonTerminatingCondition());
        std::vector<Connection> connections = findConnections(w.roadmap->graph(), clustering, never);
        PlannerStatistics statistics;
        ConnectionPaths paths{*w.roadmap, 0.05, statistics};
    };
} // namespace

TEST(ConnectionPaths, AConnectionRoundBothSidesOfTheBlockIsNotDeformableAndCheckedOnce)
{
    Clustered c;
    auto &[w, clustering, connections, statistics, paths] = c;
    ASSERT_EQ(connections.size(), 1u);
    EXPECT_EQ(connections[0].shortest.u, test::DiamondRoadmap::a);
    EXPECT_EQ(connections[0].longest.u, test::DiamondRoadmap::b);
    EXPECT_EQ(paths.deformable(clustering, connections[0], never), false);
    // The roadmap paths as they are, then shortened.
    EXPECT_EQ(statistics[Statistic::uvdChecks], 2.0);
    EXPECT_EQ(paths.deformable(clustering, connections[0], never), false);
    EXPECT_EQ(statistics[Statistic::uvdChecks], 2.0) << "the answer is remembered";
}

TEST(ConnectionPaths, AConnectionDeformableAsItIsIsNotShortened)
{
    // The diamond without its block: S-A-G and S-B-G see each other at every fraction.
    test::DiamondRoadmap w;
    w.si->setStateValidityChecker([](const ompl::base::State *) { return true; });
    const auto clustering = clusterRoadmap(w.roadmap->graph(), {w.roadmap->start(), w.roadmap->goal()}, never);
    const auto connections = findConnections(w.roadmap->graph(), clustering, never);
    ASSERT_EQ(connections.size(), 1u);
    PlannerStatistics statistics;
    ConnectionPaths paths{*w.roadmap, 0.05, statistics};
    const auto before = threadCheckCounts().motions;
    EXPECT_EQ(paths.deformable(clustering, connections[0], never), true);
    EXPECT_EQ(statistics[Statistic::uvdChecks], 1.0);
    // At most one motion check a chord; a shortening would take one a point of each path.
    const auto &g = w.roadmap->graph();
    auto length = [&](Vertex u, Vertex v) { return g[boost::edge(u, v, g).first].length; };
    const double longest = std::max(length(0, 2) + length(2, 1), length(0, 3) + length(3, 1));
    EXPECT_LE(static_cast<double>(threadCheckCounts().motions - before), std::ceil(longest / 0.05) + 1);
}

TEST(ConnectionPaths, AnInterruptedCheckHasNoAnswerAndIsNotRemembered)
{
    Clustered c;
    auto &[w, clustering, connections, statistics, paths] = c;
    const ompl::base::PlannerTerminationCondition stop([] { return true; });
    EXPECT_EQ(paths.deformable(clustering, connections[0], stop), std::nullopt);
    EXPECT_EQ(paths.deformable(clustering, connections[0], never), false);
}

TEST(ConnectionPaths, ABridgesPathRunsCentroidToCentroidShortenedAndFree)
{
    Clustered c;
    auto &[w, clustering, connections, statistics, paths] = c;
    const auto path = paths.path(clustering, connections[0].shortest, never);
    ASSERT_GE(path->getStateCount(), 2u);
    EXPECT_TRUE(path->check());
    EXPECT_EQ(test::xy(path->getState(0)), std::make_pair(0.5, 3.0));
    EXPECT_EQ(test::xy(path->getState(static_cast<unsigned int>(path->getStateCount() - 1))), std::make_pair(9.5, 3.0));
    // Shorter than S-A-G, and no shorter than the taut string over the block's corners (3, 4) and (7, 4).
    const double taut = std::hypot(2.5, 1.0) + 4.0 + std::hypot(2.5, 1.0);
    EXPECT_LT(path->length(), w.roadmap->graph()[boost::edge(0, 2, w.roadmap->graph()).first].length +
                                  w.roadmap->graph()[boost::edge(2, 1, w.roadmap->graph()).first].length);
    EXPECT_GE(path->length(), taut - 1e-9);
    EXPECT_EQ(paths.path(clustering, connections[0].shortest, never), path) << "shortened once";
}
