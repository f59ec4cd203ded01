#include "pipeline/PathShortening.h"

#include "TestWorlds.h"
#include "pipeline/Deformation.h"

#include <gtest/gtest.h>

using namespace ctopprm;

namespace
{
    const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();
}

//  y
//  4 +--------------------+
//    |        ____        |
//  3 |   ____/    \____   |     a detour over the box, pulled taut
//    |  /  +--------+  \  |     against its top corners
//  2 S-'   |   X    |   '-G
//    |     +--------+     |
//  0 +--------------------+ x
//    0     1.5     3.5    5
TEST(PathShortening, PullsADetourTautAndKeepsItsClass)
{
    // A fine motion resolution: a coarse discrete validator lets a taut
    // motion cut the corners, and the second pass then keeps the first's path.
    const auto si = test::planarWorld(5, 4, {{1.5, 1.0, 3.5, 2.5}}, 0.0005);
    const auto detour = test::polyline(si, {{0.2, 2}, {0.5, 3.8}, {2.5, 3.8}, {4.5, 3.8}, {4.8, 2}});
    ASSERT_TRUE(detour.check());
    const auto shortened = shortenPath(detour, 0.05, never);
    EXPECT_TRUE(shortened.check());
    EXPECT_LT(shortened.length(), detour.length() - 1.0);
    // Taut over the corners (1.5, 2.5) and (3.5, 2.5): at least the length
    // of S -> corner -> corner -> G.
    const double taut = std::hypot(1.3, 0.5) + 2.0 + std::hypot(1.3, 0.5);
    EXPECT_GE(shortened.length(), taut - 1e-6);
    // Greedy visibility passes come close to taut, not exactly there.
    EXPECT_LT(shortened.length(), 1.05 * taut);
    EXPECT_EQ(uvdDeformable(shortened, detour, 0.02, never), true);
    EXPECT_EQ(test::xy(shortened.getState(0)), test::xy(detour.getState(0)));
    EXPECT_EQ(test::xy(shortened.getState(static_cast<unsigned int>(shortened.getStateCount() - 1))),
              test::xy(detour.getState(4)));
}

TEST(PathShortening, StraightensAFreeZigzagToASegment)
{
    const auto si = test::planarWorld(5, 4, {});
    const auto zigzag = test::polyline(si, {{0, 0}, {1, 3}, {2, 0}, {3, 3}, {4, 0}});
    const auto shortened = shortenPath(zigzag, 0.1, never);
    EXPECT_NEAR(shortened.length(), 4.0, 1e-9);
    EXPECT_EQ(shortened.getStateCount(), 2u);
}

TEST(PathShortening, ReturnsAValidPathWhenInterrupted)
{
    const auto si = test::planarWorld(5, 4, {{1.5, 1.0, 3.5, 2.5}});
    const auto detour = test::polyline(si, {{0.2, 2}, {0.5, 3.8}, {4.5, 3.8}, {4.8, 2}});
    const auto stopped = shortenPath(detour, 0.05, ompl::base::PlannerTerminationCondition([] { return true; }));
    EXPECT_TRUE(stopped.check());
    EXPECT_LE(stopped.length(), detour.length() + 1e-9);
}

TEST(PathShortening, KeepsNoUncheckedPointWhereACoarseMotionCheckSteppedOverAnObstacle)
{
    // A sliver at x = 0.5: OMPL's discrete check every 0.4 m (at x = 1/3, 2/3) passes the
    // motion (0, 0) -> (1, 0) over it; the path's points every 0.25 m put
    // one inside. No state of the result may be invalid.
    const auto si = test::planarWorld(5, 5, {{0.45, -1, 0.55, 1}}, 0.4);
    const auto path = test::polyline(si, {{0, 0}, {1, 0}, {1, 2}});
    ASSERT_TRUE(si->checkMotion(path.getState(0), path.getState(1)));
    const auto shortened = shortenPath(path, 0.25, never);
    for (unsigned int i = 0; i < shortened.getStateCount(); ++i)
        EXPECT_TRUE(si->isValid(shortened.getState(i))) << "state " << i;
    EXPECT_LE(shortened.length(), path.length() + 1e-9);
}
