#include "pipeline/Roadmap.h"

#include "TestWorlds.h"
#include "pipeline/SeededSampler.h"

#include <gtest/gtest.h>

using namespace ctopprm;

namespace
{
    const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();

    //  y
    //  4 +--------------+
    //    |    |    |    |     two walls with one gap each
    //  3 |    |    |    |
    //    S    |    |    G
    //  1 |         |    |
    //  0 +--------------+ x
    //    0    2    3    5
    ompl::base::SpaceInformationPtr world()
    {
        return test::planarWorld(5, 4, {{1.9, 1.2, 2.1, 4}, {2.9, 0, 3.1, 2.8}});
    }

    /// The query of every test: across the world at mid height.
    ompl::geometric::PathGeometric query(const ompl::base::SpaceInformationPtr &si)
    {
        return test::polyline(si, {{0.3, 2}, {4.7, 2}});
    }

    RoadmapSettings settings(unsigned int neighbours, unsigned int samplingAttempts)
    {
        RoadmapSettings s;
        s.neighbours = neighbours;
        s.samplingAttempts = samplingAttempts;
        return s;
    }
} // namespace

TEST(Roadmap, JoinsEachSampleToAtMostKNearestByFreeMotions)
{
    const auto si = world();
    const auto ends = query(si);
    Roadmap roadmap(si, ends.getState(0), ends.getState(1));
    SeededSampler sampler(si, 7);
    RoadmapBuilder builder(roadmap, sampler, settings(8, 100));
    EXPECT_EQ(builder.grow(298, never), 298u);
    ASSERT_EQ(roadmap.vertexCount(), 300u);
    const auto &g = roadmap.graph();
    for (auto v : boost::make_iterator_range(boost::vertices(g)))
        EXPECT_TRUE(si->isValid(roadmap.state(v)));
    for (auto e : boost::make_iterator_range(boost::edges(g)))
    {
        const auto *a = roadmap.state(boost::source(e, g));
        const auto *b = roadmap.state(boost::target(e, g));
        EXPECT_TRUE(si->checkMotion(a, b));
        EXPECT_DOUBLE_EQ(g[e].length, si->distance(a, b));
    }
    // Each vertex tried its own 8 nearest; others may have tried it too.
    EXPECT_LE(roadmap.edgeCount(), 300u * 8u);
    EXPECT_GT(roadmap.edgeCount(), 300u * 2u);
}

TEST(Roadmap, ShortestPathThreadsBothGaps)
{
    const auto si = world();
    const auto ends = query(si);
    Roadmap roadmap(si, ends.getState(0), ends.getState(1));
    SeededSampler sampler(si, 3);
    RoadmapBuilder builder(roadmap, sampler, settings(10, 100));
    builder.grow(398, never);
    const auto path = shortestPath(roadmap, roadmap.start(), roadmap.goal(), never);
    ASSERT_TRUE(path);
    EXPECT_EQ(path->vertices.front(), roadmap.start());
    EXPECT_EQ(path->vertices.back(), roadmap.goal());
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < path->vertices.size(); ++i)
    {
        const auto *a = roadmap.state(path->vertices[i]);
        const auto *b = roadmap.state(path->vertices[i + 1]);
        EXPECT_TRUE(si->checkMotion(a, b));
        length += si->distance(a, b);
    }
    EXPECT_NEAR(path->length, length, 1e-9);
    // Under the first wall (y < 1.2) and over the second (y > 2.8) at least.
    EXPECT_GT(path->length, 4.4 + 1.0);
}

TEST(Roadmap, NoPathBetweenSeparatedRegions)
{
    const auto si = test::planarWorld(5, 4, {{2, 0, 3, 4}});
    const auto ends = query(si);
    Roadmap roadmap(si, ends.getState(0), ends.getState(1));
    SeededSampler sampler(si, 1);
    RoadmapBuilder builder(roadmap, sampler, settings(8, 100));
    builder.grow(98, never);
    EXPECT_FALSE(shortestPath(roadmap, roadmap.start(), roadmap.goal(), never));
}

TEST(Roadmap, GivesUpAfterTheSamplingAttemptsInABlockedSpace)
{
    const auto si = test::planarWorld(5, 4, {{-1, -1, 6, 5}});
    const auto ends = query(si);
    Roadmap roadmap(si, ends.getState(0), ends.getState(1));
    SeededSampler sampler(si, 1);
    RoadmapBuilder builder(roadmap, sampler, settings(8, 10));
    EXPECT_EQ(builder.grow(100, never), 0u);
    EXPECT_EQ(roadmap.vertexCount(), 2u);
}

TEST(Roadmap, ShortestPathStopsWhenTheTimeIsUp)
{
    const auto si = world();
    const auto ends = query(si);
    Roadmap roadmap(si, ends.getState(0), ends.getState(1));
    SeededSampler sampler(si, 3);
    RoadmapBuilder builder(roadmap, sampler, settings(10, 100));
    builder.grow(2000, never);
    ASSERT_TRUE(shortestPath(roadmap, roadmap.start(), roadmap.goal(), never));
    EXPECT_FALSE(shortestPath(roadmap, roadmap.start(), roadmap.goal(),
                              ompl::base::PlannerTerminationCondition([] { return true; })));
}

namespace
{
    //  y
    // 10 +----+--+----+
    //    |    |  |    |     a wall 2 thick with a slot 0.4 wide
    //    |    |  |    |
    //  5 S           G
    //    |    |  |    |
    //  0 +----+--+----+ x
    //    0    4  6    10
    ompl::base::SpaceInformationPtr slottedWall()
    {
        return test::planarWorld(10, 10, {{4, 0, 6, 4.8}, {4, 5.2, 6, 10}});
    }

    RoadmapSettings bridgeSettings(double share, unsigned int attempts)
    {
        auto s = settings(8, 100);
        s.samples = 52;
        s.bridges = {share, attempts, 1.0};
        return s;
    }
} // namespace

TEST(Roadmap, BridgeSamplesLieInTheNarrowPassage)
{
    // The midpoint of two states in the wall has x in [4, 6]; valid, it is in the slot.
    const auto si = slottedWall();
    const auto ends = test::polyline(si, {{1, 5}, {9, 5}});
    Roadmap roadmap(si, ends.getState(0), ends.getState(1));
    SeededSampler sampler(si, 5);
    RoadmapBuilder builder(roadmap, sampler, bridgeSettings(1.0, 5000));
    ASSERT_EQ(builder.grow(50, never), 50u);
    for (Vertex v = 2; v < roadmap.vertexCount(); ++v)
    {
        const auto [x, y] = test::xy(roadmap.state(v));
        EXPECT_TRUE(x >= 4 && x <= 6 && y > 4.8 && y < 5.2) << x << ", " << y;
    }
    EXPECT_TRUE(shortestPath(roadmap, roadmap.start(), roadmap.goal(), never));
}

TEST(Roadmap, SamplesTheBridgeTestsDoNotFindAreUniform)
{
    const auto si = slottedWall();
    const auto ends = test::polyline(si, {{1, 5}, {9, 5}});
    Roadmap roadmap(si, ends.getState(0), ends.getState(1));
    SeededSampler sampler(si, 5);
    RoadmapBuilder builder(roadmap, sampler, bridgeSettings(0.5, 0));
    ASSERT_EQ(builder.grow(50, never), 50u);
    unsigned int inSlot = 0;
    for (Vertex v = 2; v < roadmap.vertexCount(); ++v)
    {
        const auto [x, y] = test::xy(roadmap.state(v));
        EXPECT_TRUE(si->isValid(roadmap.state(v)));
        inSlot += x >= 4 && x <= 6;
    }
    // The slot is 0.8 of the 80.8 free area: 0.5 samples expected there.
    EXPECT_LE(inSlot, 3u);
}

TEST(Roadmap, PathViewReadsTheRoadmapsOwnStatesAndLeavesThemToIt)
{
    const auto si = world();
    const auto ends = query(si);
    Roadmap roadmap(si, ends.getState(0), ends.getState(1));
    {
        const RoadmapPathView view(roadmap, {roadmap.start(), roadmap.goal(), roadmap.start()});
        ASSERT_EQ(view.path().getStateCount(), 3u);
        EXPECT_EQ(view.path().getState(0), roadmap.state(roadmap.start()));
        EXPECT_EQ(view.path().getState(1), roadmap.state(roadmap.goal()));
        EXPECT_DOUBLE_EQ(view.path().length(), 2 * 4.4);
        const auto copy = toPath(roadmap, {roadmap.start(), roadmap.goal()});
        EXPECT_NE(copy.getState(0), roadmap.state(roadmap.start()));
    }
    // The view is gone; the roadmap's states are still its own.
    EXPECT_EQ(test::xy(roadmap.state(roadmap.goal())), std::make_pair(4.7, 2.0));
}
