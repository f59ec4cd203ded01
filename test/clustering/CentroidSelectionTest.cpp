#include "clustering/CentroidSelection.h"

#include <gtest/gtest.h>

using namespace ctopprm;

namespace
{
    //  Three clusters on a line of vertices, centroids 0, 1 and 2; vertex 3
    //  sits in cluster 0 (distance 1), vertex 4 in cluster 1 (distance 2),
    //  vertex 5 in cluster 2 (distance 1).
    Clustering threeClusters()
    {
        Clustering c;
        c.centroids = {0, 1, 2};
        c.cluster = {0, 1, 2, 0, 1, 2};
        c.distance = {0, 0, 0, 1, 2, 1};
        c.parent = {0, 1, 2, 0, 1, 2};
        return c;
    }

    Connection connection(int a, int b, ClusterBridge shortest, ClusterBridge longest)
    {
        return {a, b, shortest, longest};
    }

    // (0,1): ratio 10 / 5 = 2; (1,2): ratio 9 / 3 = 3; (0,2): ratio 1 (a single bridge).
    std::vector<Connection> connections()
    {
        return {connection(0, 1, {3, 1, 5}, {3, 4, 10}), connection(0, 2, {3, 5, 4}, {3, 5, 4}),
                connection(1, 2, {1, 2, 3}, {4, 5, 9})};
    }
} // namespace

TEST(CentroidSelection, TakesHighestRatioNonDeformableConnection)
{
    const auto c = threeClusters();
    // Nothing deformable: (1,2) has the highest ratio; of its longest bridge
    // 4-5, vertex 5 (distance 1) is nearer its centroid than 4 (distance 2).
    const auto chosen = chooseCentroid(connections(), c, [](const Connection &) { return false; });
    ASSERT_TRUE(chosen);
    EXPECT_EQ(*chosen, 5u);
}

TEST(CentroidSelection, SkipsDeformableConnections)
{
    const auto c = threeClusters();
    // (1,2) is deformable, so (0,1) wins: bridge 3-4, vertex 3 is nearer.
    const auto chosen = chooseCentroid(connections(), c, [](const Connection &k) { return k.a == 1; });
    ASSERT_TRUE(chosen);
    EXPECT_EQ(*chosen, 3u);
}

TEST(CentroidSelection, AddsNothingWhenAllDeformableAboveMinimum)
{
    const auto c = threeClusters();
    EXPECT_FALSE(chooseCentroid(connections(), c, [](const Connection &) { return true; }));
}

TEST(CentroidSelection, SplitsLongestConnectionBelowMinimum)
{
    const auto c = threeClusters();
    // All deformable but below the minimum: the longest P_max is (0,1)'s, cost 10.
    const auto chosen = chooseLongestConnectionCentroid(connections(), c);
    ASSERT_TRUE(chosen);
    EXPECT_EQ(*chosen, 3u);
}

TEST(CentroidSelection, NeverChoosesAnExistingCentroid)
{
    auto c = threeClusters();
    // A bridge straight between two centroids cannot be split.
    const std::vector<Connection> direct{connection(0, 1, {0, 1, 2}, {0, 1, 6})};
    EXPECT_FALSE(chooseCentroid(direct, c, [](const Connection &) { return false; }));
    EXPECT_FALSE(chooseLongestConnectionCentroid(direct, c));
}

TEST(CentroidSelection, SplitsTheWidestCycleThatWrapsRoundAnObstacle)
{
    const auto c = threeClusters();
    // Cycle of cluster 1 through 4 (distance 2) and 1 (its centroid); cycle of cluster 0 through 3.
    const std::vector<ClusterCycle> cycles{{0, 0, 3, 9.0, 1.0}, {1, 1, 4, 8.0, 2.0}};
    // Both wrap: the wider first, at its end farther from the centroid.
    EXPECT_EQ(chooseCycleCentroid(cycles, c, [](const ClusterCycle &) { return false; }), Vertex{4});
    // The wider one is deformable: the other is split.
    EXPECT_EQ(chooseCycleCentroid(cycles, c, [](const ClusterCycle &k) { return k.cluster == 1; }), Vertex{3});
    EXPECT_EQ(chooseCycleCentroid(cycles, c, [](const ClusterCycle &) { return true; }), std::nullopt);
}
