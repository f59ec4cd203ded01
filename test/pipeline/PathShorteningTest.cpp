#include "pipeline/PathShortening.h"

#include "TestWorlds.h"
#include "pipeline/CheckCounts.h"
#include "pipeline/Deformation.h"
#include "pipeline/SharedStatePaths.h"
#include "pipeline/StatePool.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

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
    StatePool pool(si);
    const auto detour = test::polyline(si, {{0.2, 2}, {0.5, 3.8}, {2.5, 3.8}, {4.5, 3.8}, {4.8, 2}});
    ASSERT_TRUE(detour.check());
    const auto shortened = shortenPath(detour, 0.05, never, pool);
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
    StatePool pool(si);
    const auto zigzag = test::polyline(si, {{0, 0}, {1, 3}, {2, 0}, {3, 3}, {4, 0}});
    const auto shortened = shortenPath(zigzag, 0.1, never, pool);
    EXPECT_NEAR(shortened.length(), 4.0, 1e-9);
    EXPECT_EQ(shortened.getStateCount(), 2u);
}

TEST(PathShortening, ReturnsAValidPathWhenInterrupted)
{
    const auto si = test::planarWorld(5, 4, {{1.5, 1.0, 3.5, 2.5}});
    StatePool pool(si);
    const auto detour = test::polyline(si, {{0.2, 2}, {0.5, 3.8}, {4.5, 3.8}, {4.8, 2}});
    const auto stopped = shortenPath(detour, 0.05, ompl::base::PlannerTerminationCondition([] { return true; }), pool);
    EXPECT_TRUE(stopped.check());
    EXPECT_LE(stopped.length(), detour.length() + 1e-9);
}

TEST(PathShortening, KeepsNoUncheckedPointWhereACoarseMotionCheckSteppedOverAnObstacle)
{
    // A sliver at x = 0.5: OMPL's discrete check every 0.4 m (at x = 1/3, 2/3) passes the
    // motion (0, 0) -> (1, 0) over it; the path's points every 0.25 m put
    // one inside. No state of the result may be invalid.
    const auto si = test::planarWorld(5, 5, {{0.45, -1, 0.55, 1}}, 0.4);
    StatePool pool(si);
    const auto path = test::polyline(si, {{0, 0}, {1, 0}, {1, 2}});
    ASSERT_TRUE(si->checkMotion(path.getState(0), path.getState(1)));
    const auto shortened = shortenPath(path, 0.25, never, pool);
    for (unsigned int i = 0; i < shortened.getStateCount(); ++i)
        EXPECT_TRUE(si->isValid(shortened.getState(i))) << "state " << i;
    EXPECT_LE(shortened.length(), path.length() + 1e-9);
}

TEST(PathShortening, TighteningCutsTheCornerThePullCannotSeePast)
{
    // Up through the lower tunnel, left under the upper wall, through its
    // tunnel and right to G: the pull stops at the free corner in the lower
    // tunnel, whose neighbours hug the tunnel's edges and see no further.
    const auto si = test::tunnelWalls(false);
    StatePool pool(si);
    const auto raw = test::polyline(si, {{2, 1}, {16.8, 5}, {17.12, 7.42}, {2.33, 9.34}, {1.11, 12.32}, {18, 15}});
    ASSERT_TRUE(raw.check());
    // Taut over the tunnels' inner edges: S, (15, 6), (15, 7.5), (3.4, 11), (3.4, 12.5), G.
    const double taut = std::hypot(13.0, 5.0) + 1.5 + std::hypot(11.6, 3.5) + 1.5 + std::hypot(14.6, 2.5);
    auto pulled = raw;
    for (int pass = 0; pass < 2; ++pass)
        pulled = shortenPath(pulled, 0.05, never, pool);
    ASSERT_GT(pulled.length(), 1.05 * taut);
    const auto tightened = tightenPath(pulled, 0.05, never, pool);
    EXPECT_TRUE(tightened.check());
    EXPECT_GE(tightened.length(), taut - 1e-6);
    EXPECT_LT(tightened.length(), 1.01 * taut);
    EXPECT_EQ(test::xy(tightened.getState(0)), test::xy(raw.getState(0)));
    EXPECT_EQ(test::xy(tightened.getState(static_cast<unsigned int>(tightened.getStateCount() - 1))),
              test::xy(raw.getState(5)));
}

TEST(PathShortening, CutsAFreeCornerUpToTheSegmentsMidpoints)
{
    const auto si = test::planarWorld(5, 4, {});
    StatePool pool(si);
    const auto corner = test::polyline(si, {{0, 0}, {2, 2}, {4, 0}});
    const auto cut = cutCorners(corner, 0.1, never, pool);
    // The chord's ends step 0.1 m along the 2.83 m segments and stop at
    // their midpoints: 14 steps, 0.49 of the way.
    ASSERT_EQ(cut.getStateCount(), 4u);
    const double dx = 14 * 0.1 / std::sqrt(2.0);
    EXPECT_NEAR(test::xy(cut.getState(1)).first, 2 - dx, 1e-9);
    EXPECT_NEAR(test::xy(cut.getState(2)).first, 2 + dx, 1e-9);
    EXPECT_NEAR(cut.length(), 4 * std::hypot(1.0, 1.0) - 2 * dx * std::sqrt(2.0) + 2 * dx, 1e-9);
}

TEST(PathShortening, DropsAVertexNextToTheLastOneKept)
{
    // (2, 2.05) is 0.05 m past (2, 2): a corner split in two, dropped.
    const auto si = test::planarWorld(5, 4, {});
    StatePool pool(si);
    const auto split = test::polyline(si, {{0, 0}, {2, 2}, {2, 2.05}, {4, 0}});
    const auto cut = cutCorners(split, 0.1, never, pool);
    ASSERT_EQ(cut.getStateCount(), 4u);
    for (unsigned int i = 0; i < cut.getStateCount(); ++i)
        EXPECT_NE(test::xy(cut.getState(i)), std::make_pair(2.0, 2.05)) << "state " << i;
    EXPECT_LT(cut.length(), split.length());
}

TEST(PathShortening, LeavesACornerAgainstAnObstacleAsItIs)
{
    // The corner wraps the box's corner (3, 1): the first chord cuts into it.
    const auto si = test::planarWorld(5, 5, {{1, 1, 3, 3}}, 0.001);
    StatePool pool(si);
    const auto corner = test::polyline(si, {{0, 0.999}, {3.001, 0.999}, {3.001, 4}});
    ASSERT_TRUE(corner.check());
    const auto cut = cutCorners(corner, 0.1, never, pool);
    ASSERT_EQ(cut.getStateCount(), 3u);
    EXPECT_EQ(test::xy(cut.getState(1)), test::xy(corner.getState(1)));
}

TEST(PathShortening, CutsNothingWhenStopped)
{
    const auto si = test::planarWorld(5, 4, {});
    StatePool pool(si);
    const auto corner = test::polyline(si, {{0, 0}, {2, 2}, {4, 0}});
    const auto cut = cutCorners(corner, 0.1, ompl::base::PlannerTerminationCondition([] { return true; }), pool);
    EXPECT_EQ(cut.getStateCount(), 3u);
    EXPECT_DOUBLE_EQ(cut.length(), corner.length());
}

namespace
{
    /// Four paths round two boxes, in pairs with a common prefix, as the raw
    /// paths of a cluster graph are: the first two share their first three
    /// states, the last two their first two and a different start from the
    /// first pair's.
    std::vector<ompl::geometric::PathGeometric> pathsWithCommonPrefixes(const ompl::base::SpaceInformationPtr &si)
    {
        return {test::polyline(si, {{0.2, 2}, {0.5, 3.8}, {2.5, 3.8}, {4.5, 3.8}, {4.8, 2}}),
                test::polyline(si, {{0.2, 2}, {0.5, 3.8}, {2.5, 3.8}, {3.8, 3.5}, {4.8, 2}}),
                test::polyline(si, {{0.2, 1.9}, {0.5, 0.2}, {2.5, 0.2}, {4.5, 0.2}, {4.8, 2}}),
                test::polyline(si, {{0.2, 1.9}, {0.5, 0.2}, {3.6, 0.7}, {4.8, 2}})};
    }

    void expectSamePaths(const ompl::geometric::PathGeometric &a, const ompl::geometric::PathGeometric &b)
    {
        ASSERT_EQ(a.getStateCount(), b.getStateCount());
        for (unsigned int i = 0; i < a.getStateCount(); ++i)
            EXPECT_EQ(test::xy(a.getState(i)), test::xy(b.getState(i))) << "state " << i;
    }

    std::uint64_t motionsOf(const std::function<void()> &work)
    {
        const auto before = threadCheckCounts().motions;
        work();
        return threadCheckCounts().motions - before;
    }

    /// pullEachSharing()'s results at Delta d = 0.05, copied out (each copy owns its states).
    std::vector<ompl::geometric::PathGeometric> pulledCopies(const std::vector<ompl::geometric::PathGeometric> &paths,
                                                             const ompl::base::PlannerTerminationCondition &ptc,
                                                             StatePool &pool)
    {
        SharedStatePaths results(pool);
        pullEachSharing(paths, 0.05, ptc, pool, results);
        return results.paths();
    }
} // namespace

TEST(PathShortening, PullsEachPathAsAloneWithFewerChecksOnCommonPrefixes)
{
    const auto si = test::planarWorld(5, 4, {{1.5, 2.6, 3.5, 3.2}, {1.5, 0.8, 3.5, 1.4}}, 0.001);
    StatePool pool(si);
    const auto paths = pathsWithCommonPrefixes(si);
    for (const auto &p : paths)
        ASSERT_TRUE(p.check());
    std::vector<ompl::geometric::PathGeometric> alone;
    const auto aloneChecks = motionsOf([&] {
        for (const auto &p : paths)
            alone.push_back(pulledCopies({p}, never, pool).front());
    });
    std::vector<ompl::geometric::PathGeometric> together;
    const auto togetherChecks = motionsOf([&] { together = pulledCopies(paths, never, pool); });
    ASSERT_EQ(together.size(), paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i)
    {
        SCOPED_TRACE(i);
        expectSamePaths(together[i], alone[i]);
        EXPECT_TRUE(together[i].check());
        EXPECT_LT(together[i].length(), paths[i].length());
    }
    EXPECT_LT(togetherChecks, aloneChecks);
}

TEST(PathShortening, CutsEachPathAsAloneWithFewerChecksOnCommonPrefixes)
{
    const auto si = test::planarWorld(5, 4, {{1.5, 2.6, 3.5, 3.2}, {1.5, 0.8, 3.5, 1.4}}, 0.001);
    StatePool pool(si);
    const auto paths = pathsWithCommonPrefixes(si);
    for (const auto &p : paths)
        ASSERT_TRUE(p.check());
    std::vector<ompl::geometric::PathGeometric> alone;
    const auto aloneChecks = motionsOf([&] {
        for (const auto &p : paths)
            alone.push_back(cutCorners(p, 0.05, never, pool));
    });
    std::vector<ompl::geometric::PathGeometric> together;
    const auto togetherChecks = motionsOf([&] { together = cutCornersEach(paths, 0.05, never, pool); });
    ASSERT_EQ(together.size(), paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i)
    {
        SCOPED_TRACE(i);
        expectSamePaths(together[i], alone[i]);
        EXPECT_TRUE(together[i].check());
    }
    EXPECT_LT(togetherChecks, aloneChecks);
}

TEST(PathShortening, PullsNoMorePathsOnceStopped)
{
    const auto si = test::planarWorld(5, 4, {{1.5, 2.6, 3.5, 3.2}, {1.5, 0.8, 3.5, 1.4}});
    StatePool pool(si);
    const auto stopped = ompl::base::PlannerTerminationCondition([] { return true; });
    EXPECT_TRUE(pulledCopies(pathsWithCommonPrefixes(si), stopped, pool).empty());
    EXPECT_TRUE(cutCornersEach(pathsWithCommonPrefixes(si), 0.05, stopped, pool).empty());
}

TEST(PathShortening, SharedPullsHoldEachStateTheyHaveInCommonOnce)
{
    const auto si = test::planarWorld(5, 4, {{1.5, 2.6, 3.5, 3.2}, {1.5, 0.8, 3.5, 1.4}}, 0.001);
    StatePool pool(si);
    const auto paths = pathsWithCommonPrefixes(si);
    SharedStatePaths results(pool);
    pullEachSharing(paths, 0.05, never, pool, results);
    const auto &pulled = results.paths();
    ASSERT_EQ(pulled.size(), paths.size());
    // The first and third paths begin no other: their results start at
    // their own first states, not copies.
    EXPECT_EQ(pulled[0].getState(0), paths[0].getState(0));
    EXPECT_EQ(pulled[2].getState(0), paths[2].getState(0));
    // The second and fourth begin as the one before: their pulls replay
    // that one's result on their common points, the same states: its start
    // and, where the first anchor's reach ends among three common points
    // (the second path), the state it reached.
    EXPECT_EQ(pulled[3].getState(0), pulled[2].getState(0));
    EXPECT_EQ(pulled[1].getState(0), pulled[0].getState(0));
    ASSERT_GE(pulled[0].getStateCount(), 2u);
    ASSERT_GE(pulled[1].getStateCount(), 2u);
    EXPECT_EQ(pulled[1].getState(1), pulled[0].getState(1));
}

TEST(PathShortening, ASharedPullLeftByAnExceptionFreesNoStateItShares)
{
    // Under AddressSanitizer a result freeing the states it shares is a
    // double free; here the paths read afterwards must be whole.
    const auto si = test::planarWorld(5, 4, {{1.5, 2.6, 3.5, 3.2}, {1.5, 0.8, 3.5, 1.4}}, 0.001);
    const auto paths = pathsWithCommonPrefixes(si);
    const auto lengths = [&] {
        std::vector<double> result;
        for (const auto &p : paths)
            result.push_back(p.length());
        return result;
    }();
    for (const int limit : {1, 5, 20, 60})
    {
        SCOPED_TRACE(limit);
        si->setMotionValidator(std::make_shared<test::ThrowingMotionValidator>(si, limit));
        StatePool pool(si);
        {
            SharedStatePaths results(pool);
            EXPECT_THROW(pullEachSharing(paths, 0.05, never, pool, results), std::runtime_error);
        }
        for (std::size_t i = 0; i < paths.size(); ++i)
            EXPECT_EQ(paths[i].length(), lengths[i]);
    }
}

//  y
//  4 +----------------------+
//    |    ____X______       |    two ways to the wall's top that share the
//  3 |  //    +--+   \      |    rest: the pull from S of either anchors at
//    | ||     |  |    \     |    the same point past X, and the second goes
//  1 S-'      |  |     '--G |    on as the first did
//  0 +--------+--+----------+ x
//    0        1 1.4         5
TEST(PathShortening, PullGoesOnAsAnEarlierOneFromAnAnchorOnACommonSuffix)
{
    const auto si = test::planarWorld(5, 4, {{1.0, 0.0, 1.4, 3.0}}, 0.001);
    StatePool pool(si);
    const std::vector<ompl::geometric::PathGeometric> paths{
        test::polyline(si, {{0.2, 1}, {0.3, 2.0}, {0.5, 3.5}, {1.2, 3.5}, {2.0, 3.5}, {4.0, 2.0}, {4.8, 1}}),
        test::polyline(si, {{0.2, 1}, {0.1, 2.5}, {0.5, 3.5}, {1.2, 3.5}, {2.0, 3.5}, {4.0, 2.0}, {4.8, 1}})};
    for (const auto &p : paths)
        ASSERT_TRUE(p.check());
    std::vector<ompl::geometric::PathGeometric> alone;
    const auto aloneChecks = motionsOf([&] {
        for (const auto &p : paths)
            alone.push_back(pulledCopies({p}, never, pool).front());
    });
    std::vector<ompl::geometric::PathGeometric> together;
    const auto togetherChecks = motionsOf([&] { together = pulledCopies(paths, never, pool); });
    ASSERT_EQ(together.size(), 2u);
    for (std::size_t i = 0; i < paths.size(); ++i)
    {
        SCOPED_TRACE(i);
        expectSamePaths(together[i], alone[i]);
        EXPECT_TRUE(together[i].check());
    }
    // The second pull checks only up to its first anchor.
    EXPECT_LT(togetherChecks, aloneChecks * 3 / 4);
}

TEST(PathShortening, CertifiedHullsGiveThePathsOfPointByPointWithFewerMotionChecks)
{
    const std::vector<test::Rect> boxes{{1.5, 1.0, 3.5, 2.5}};
    const auto plain = test::planarWorld(5, 4, boxes, 0.0005);
    const auto certified = test::planarWorld(5, 4, boxes, 0.0005);
    certified->setMotionValidator(std::make_shared<test::RectangleHullValidator>(certified, boxes));
    StatePool plainPool(plain);
    StatePool certifiedPool(certified);
    const std::vector<std::pair<double, double>> detour{{0.2, 2}, {0.5, 3.8}, {2.5, 3.8}, {4.5, 3.8}, {4.8, 2}};
    const auto before = threadCheckCounts();
    const auto pointwise = shortenPath(test::polyline(plain, detour), 0.05, never, plainPool);
    const auto middle = threadCheckCounts();
    const auto fans = shortenPath(test::polyline(certified, detour), 0.05, never, certifiedPool);
    const auto after = threadCheckCounts();
    expectSamePaths(fans, pointwise);
    EXPECT_EQ(middle.hulls, before.hulls);
    EXPECT_GT(after.hulls, middle.hulls);
    EXPECT_LT(after.motions - middle.motions, middle.motions - before.motions);
    // A corner in free space above the box: its whole sweep is one certificate.
    const std::vector<std::pair<double, double>> corner{{0.2, 3.2}, {2.5, 3.9}, {4.8, 3.2}};
    const auto cutPointwise = cutCorners(test::polyline(plain, corner), 0.05, never, plainPool);
    const auto hullsBefore = threadCheckCounts().hulls;
    const auto cutWithHulls = cutCorners(test::polyline(certified, corner), 0.05, never, certifiedPool);
    expectSamePaths(cutWithHulls, cutPointwise);
    EXPECT_EQ(cutWithHulls.getStateCount(), 4u);
    EXPECT_GT(threadCheckCounts().hulls, hullsBefore);
}

namespace
{
    const std::vector<test::Rect> threeRectangles{{1.0, 1.0, 1.6, 2.6}, {2.4, 0.4, 3.0, 2.0}, {3.6, 1.6, 4.2, 3.4}};

    /// A free zigzag across the 5 x 4 world of \p si from x = 0.2 to beyond
    /// x = 4.4, each step right drawn from [minStep, maxStep] until the
    /// segment to it is free; empty when one could not be drawn.
    std::vector<std::pair<double, double>> randomFreeZigzag(ompl::RNG &rng, const ompl::base::SpaceInformationPtr &si,
                                                            double minStep, double maxStep)
    {
        std::vector<std::pair<double, double>> zigzag{{0.2, rng.uniformReal(0.2, 3.8)}};
        while (zigzag.back().first < 4.4)
        {
            bool extended = false;
            for (int attempt = 0; attempt < 50 && !extended; ++attempt)
            {
                const std::pair<double, double> next{
                    std::min(4.8, zigzag.back().first + rng.uniformReal(minStep, maxStep)), rng.uniformReal(0.1, 3.9)};
                extended = test::polyline(si, {zigzag.back(), next}).check();
                if (extended)
                    zigzag.push_back(next);
            }
            if (!extended)
                return {};
        }
        return zigzag;
    }

    /// Calls \p visit(zigzag) for each of \p trials random free zigzags
    /// (randomFreeZigzag(), drawn with \p seed) that could be drawn, and
    /// returns how many could.
    template <typename Visit>
    int forEachRandomFreeZigzag(std::uint32_t seed, const ompl::base::SpaceInformationPtr &si, int trials,
                                double minStep, double maxStep, Visit &&visit)
    {
        ompl::RNG rng(seed);
        int drawn = 0;
        for (int trial = 0; trial < trials; ++trial)
        {
            const auto zigzag = randomFreeZigzag(rng, si, minStep, maxStep);
            if (zigzag.empty())
                continue;
            ++drawn;
            SCOPED_TRACE(trial);
            visit(zigzag);
        }
        return drawn;
    }
} // namespace

TEST(PathShortening, CertifiedHullsNeverChangeAPullOrACut)
{
    // Random zigzags among three rectangles: with every certificate the
    // rectangle validator gives, each pull and cut is the one point by point.
    const auto plain = test::planarWorld(5, 4, threeRectangles, 0.005);
    const auto certified = test::planarWorld(5, 4, threeRectangles, 0.005);
    certified->setMotionValidator(std::make_shared<test::RectangleHullValidator>(certified, threeRectangles));
    StatePool plainPool(plain);
    StatePool certifiedPool(certified);
    const int compared = forEachRandomFreeZigzag(11, plain, 200, 0.2, 0.9, [&](const auto &zigzag) {
        const auto path = test::polyline(plain, zigzag);
        expectSamePaths(shortenPath(test::polyline(certified, zigzag), 0.05, never, certifiedPool),
                        shortenPath(path, 0.05, never, plainPool));
        expectSamePaths(cutCorners(test::polyline(certified, zigzag), 0.05, never, certifiedPool),
                        cutCorners(path, 0.05, never, plainPool));
    });
    EXPECT_GT(compared, 100);
}

TEST(PathShortening, CutsAFreeCornerDownToItsLowerBound)
{
    // A free corner is cut to within a step (Delta d) of the segments'
    // midpoints: the bound is the polyline through them.
    const auto si = test::planarWorld(5, 4, {});
    StatePool pool(si);
    const auto zigzag = test::polyline(si, {{0, 0}, {1, 3}, {2, 0}});
    const double throughMidpoints = 2 * std::hypot(0.5, 1.5) + 1.0;
    EXPECT_NEAR(cutCornersLowerBound(zigzag, 0.1), throughMidpoints, 1e-12);
    const double cut = cutCorners(zigzag, 0.1, never, pool).length();
    EXPECT_GE(cut, throughMidpoints);
    EXPECT_LT(cut, throughMidpoints + 2 * 0.1);
}

TEST(PathShortening, LowerBoundLeavesOutTheMidpointsBesideADroppedVertex)
{
    // A U-turn with a 0.19 m leg (Delta d 0.1): the first corner is cut to
    // (1, 0) and (2, 0.095), within 0.1 of the second, which is dropped;
    // the result misses the last leg's midpoint (1, 0.19) and is shorter
    // than the polyline through every midpoint.
    const auto si = test::planarWorld(5, 4, {});
    StatePool pool(si);
    const auto uTurn = test::polyline(si, {{0, 0}, {2, 0}, {2, 0.19}, {0, 0.19}});
    const auto cut = cutCorners(uTurn, 0.1, never, pool);
    ASSERT_EQ(cut.getStateCount(), 4u);
    const double everyMidpoint = 1.0 + 2.0 * std::hypot(1.0, 0.095) + 1.0;
    EXPECT_LT(cut.length(), everyMidpoint - 1e-3);
    EXPECT_NEAR(cutCornersLowerBound(uTurn, 0.1), 1.0 + std::hypot(1.0, 0.19), 1e-12);
    EXPECT_GE(cut.length(), cutCornersLowerBound(uTurn, 0.1));
}

TEST(PathShortening, NoCutIsShorterThanItsLowerBound)
{
    // Random zigzags among rectangles with steps from a fifth of Delta d
    // to ten times it: corners cut part way, cut to the midpoints, dropped.
    const auto si = test::planarWorld(5, 4, threeRectangles, 0.005);
    StatePool pool(si);
    int tight = 0;
    const int compared = forEachRandomFreeZigzag(5, si, 400, 0.02, 1.0, [&](const auto &zigzag) {
        const auto path = test::polyline(si, zigzag);
        const double bound = cutCornersLowerBound(path, 0.1);
        const double cut = cutCorners(path, 0.1, never, pool).length();
        EXPECT_GE(cut, bound - 1e-9);
        EXPECT_LE(bound, path.length() + 1e-9);
        if (bound > 0.8 * cut)
            ++tight;
    });
    EXPECT_GT(compared, 200);
    // The bound is of use: most cuts come within a quarter of it.
    EXPECT_GT(tight, compared / 2);
}

namespace
{
    /// \p shorten of the polyline \p points in a width x height world of
    /// \p boxes, whose exact rectangle validator says it is exact when \p
    /// declaresExact; the checks the shortening made into \p checks. The
    /// polyline and the result are made of motions that pass.
    template <typename Shorten>
    ompl::geometric::PathGeometric withExactCheck(double width, double height, const std::vector<test::Rect> &boxes,
                                                  double resolution,
                                                  const std::vector<std::pair<double, double>> &points,
                                                  bool declaresExact, CheckCounts &checks, Shorten &&shorten)
    {
        const auto si = test::planarWorld(width, height, boxes, resolution);
        si->setMotionValidator(std::make_shared<test::ExactRectangleValidator>(si, boxes, declaresExact));
        StatePool pool(si);
        const auto path = test::polyline(si, points);
        EXPECT_TRUE(path.check());
        const auto before = threadCheckCounts();
        auto result = shorten(path, pool);
        const auto after = threadCheckCounts();
        checks = {after.states - before.states, after.motions - before.motions, after.hulls - before.hulls};
        EXPECT_TRUE(result.check());
        return result;
    }
} // namespace

TEST(PathShortening, AnExactCheckIsNotAskedAgainForThePiecesOfACutCorner)
{
    // The first corner wraps the box's corner (3, 1) and stays; the second,
    // beside the box's right side, is cut. The motions to a cut's ends are
    // pieces of the corner's segments.
    const std::vector<test::Rect> box{{1, 1, 3, 3}};
    const std::vector<std::pair<double, double>> corners{{0, 0.999}, {3.001, 0.999}, {3.001, 4}, {4.5, 4.8}};
    auto cut = [](const ompl::geometric::PathGeometric &path, StatePool &pool) {
        return cutCorners(path, 0.1, never, pool);
    };
    CheckCounts asked;
    CheckCounts trusted;
    const auto askedCut = withExactCheck(5, 5, box, 0.001, corners, false, asked, cut);
    const auto trustedCut = withExactCheck(5, 5, box, 0.001, corners, true, trusted, cut);
    expectSamePaths(trustedCut, askedCut);
    ASSERT_EQ(trustedCut.getStateCount(), 5u);
    EXPECT_EQ(test::xy(trustedCut.getState(1)), std::make_pair(3.001, 0.999));
    EXPECT_EQ(trusted.motions + 2, asked.motions);
}

TEST(PathShortening, AnExactCheckIsNotAskedForTheAnchorsOwnSegment)
{
    // From each anchor the pull's first fan lies on the anchor's own segment.
    const std::vector<test::Rect> box{{1.5, 1.0, 3.5, 2.5}};
    const std::vector<std::pair<double, double>> detour{{0.2, 2}, {0.5, 3.8}, {2.5, 3.8}, {4.5, 3.8}, {4.8, 2}};
    auto shorten = [](const ompl::geometric::PathGeometric &path, StatePool &pool) {
        return shortenPath(path, 0.05, never, pool);
    };
    CheckCounts asked;
    CheckCounts trusted;
    const auto askedPath = withExactCheck(5, 4, box, 0.0005, detour, false, asked, shorten);
    const auto trustedPath = withExactCheck(5, 4, box, 0.0005, detour, true, trusted, shorten);
    expectSamePaths(trustedPath, askedPath);
    EXPECT_LT(trustedPath.length(), 0.9 * test::polyline(test::planarWorld(5, 4, box), detour).length());
    EXPECT_LE(trusted.motions, asked.motions);
    EXPECT_LT(trusted.hulls, asked.hulls);
}
