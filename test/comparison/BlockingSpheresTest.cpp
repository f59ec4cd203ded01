#include "comparison/BlockingSpheres.h"

#include "clustering/DiamondRoadmap.h"

#include <gtest/gtest.h>

using namespace ctopprm;

namespace
{
    const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();
    const auto halfMetre = [](const ompl::base::State *) { return 0.5; };
} // namespace

TEST(BlockingSpheres, BlocksTheNarrowestVertexOfEachShortestPathInTurn)
{
    test::DiamondRoadmap w;
    const auto &r = *w.roadmap;
    std::vector<bool> blocked(r.vertexCount(), false);
    const auto found = findBlockedPaths(r, halfMetre, 30, blocked, never);
    ASSERT_EQ(found.size(), 2u);
    EXPECT_EQ(found[0].path.vertices, (std::vector<Vertex>{r.start(), test::DiamondRoadmap::a, r.goal()}));
    EXPECT_EQ(found[0].centre, test::DiamondRoadmap::a);
    EXPECT_EQ(found[1].path.vertices, (std::vector<Vertex>{r.start(), test::DiamondRoadmap::b, r.goal()}));
    EXPECT_EQ(found[1].centre, test::DiamondRoadmap::b);
    EXPECT_EQ(blocked, (std::vector<bool>{false, false, true, true}));
    // Spliced round its own blocked vertex, each path is found again.
    const auto spliced = splicePaths(r, found, blocked, never);
    ASSERT_EQ(spliced.size(), 2u);
    EXPECT_EQ(spliced[0].vertices, found[0].path.vertices);
    EXPECT_EQ(spliced[1].vertices, found[1].path.vertices);
}

TEST(BlockingSpheres, APathWithoutAnInteriorVertexHasNoCentreAndIsNotSpliced)
{
    const auto si = test::planarWorld(10, 6, {});
    const auto ends = test::polyline(si, {{0.5, 3}, {9.5, 3}});
    Roadmap r(si, ends.getState(0), ends.getState(1));
    r.addEdge(r.start(), r.goal());
    std::vector<bool> blocked(r.vertexCount(), false);
    const auto found = findBlockedPaths(r, halfMetre, 30, blocked, never);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].centre, std::nullopt);
    EXPECT_TRUE(splicePaths(r, found, blocked, never).empty());
}
