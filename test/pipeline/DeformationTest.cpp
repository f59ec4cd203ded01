#include "pipeline/Deformation.h"

#include "pipeline/CheckCounts.h"
#include "pipeline/StatePool.h"

#include "TestWorlds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

using namespace ctopprm;
using test::planarWorld;
using test::polyline;

namespace
{
    const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();

    //  y
    //  4 +-----------------+
    //    |   b above       |
    //  3 |  . ------- .    |
    //    | /  +-----+  \   |
    //  2 S    |  X  |    G |
    //    | \  +-----+  /   |
    //  1 |  . ------- .    |
    //    |   a below       |
    //  0 +-----------------+ x
    //    0  1  2   3  4   5
    const test::Rect box{1.5, 1.5, 3.5, 2.5};
} // namespace

TEST(Deformation, PathsAroundOneObstacleOnEitherSideAreNotDeformable)
{
    const auto si = planarWorld(5, 4, {box});
    const auto below = polyline(si, {{0.5, 2}, {1, 1}, {4, 1}, {4.5, 2}});
    const auto above = polyline(si, {{0.5, 2}, {1, 3}, {4, 3}, {4.5, 2}});
    ASSERT_TRUE(below.check());
    ASSERT_TRUE(above.check());
    EXPECT_EQ(uvdDeformable(below, above, 0.05, never), false);
    EXPECT_EQ(uvdDeformable(above, below, 0.05, never), false);
    EXPECT_EQ(uvdEqualFractionsFree(below, above, 0.05, never), false);
}

TEST(Deformation, PathsOnTheSameSideAreDeformable)
{
    const auto si = planarWorld(5, 4, {box});
    const auto low = polyline(si, {{0.5, 2}, {1, 0.5}, {4, 0.5}, {4.5, 2}});
    const auto high = polyline(si, {{0.5, 2}, {1.2, 1.2}, {3.8, 1.2}, {4.5, 2}});
    EXPECT_EQ(uvdDeformable(low, high, 0.05, never), true);
    EXPECT_EQ(uvdDeformable(low, low, 0.05, never), true);
    EXPECT_EQ(uvdEqualFractionsFree(low, high, 0.05, never), true);
}

namespace
{
    std::vector<std::size_t> coarseToFineOrder(std::size_t n)
    {
        std::vector<std::size_t> order;
        EXPECT_TRUE(forEachCoarseToFine(n, [&](std::size_t k) {
            order.push_back(k);
            return true;
        }));
        return order;
    }
} // namespace

TEST(Deformation, CoarseToFineOrderVisitsEveryIndexOnceEndsFirst)
{
    for (std::size_t n : {0u, 1u, 2u, 3u, 7u, 8u, 9u, 100u})
    {
        auto order = coarseToFineOrder(n);
        ASSERT_EQ(order.size(), n);
        if (n > 0)
            EXPECT_EQ(order.front(), 0u);
        std::sort(order.begin(), order.end());
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_EQ(order[i], i);
    }
    // For 9 fractions: the ends and the middle first, then the quarters.
    const std::vector<std::size_t> nine{0, 8, 4, 2, 6, 1, 3, 5, 7};
    EXPECT_EQ(coarseToFineOrder(9), nine);
}

TEST(Deformation, CoarseToFineOrderStopsWhenTheVisitSaysSo)
{
    std::vector<std::size_t> visited;
    EXPECT_FALSE(forEachCoarseToFine(9, [&](std::size_t k) {
        visited.push_back(k);
        return k != 4;
    }));
    EXPECT_EQ(visited, (std::vector<std::size_t>{0, 8, 4}));
}

//  Two taut paths round the same corner C of a block, one a little longer:
//  at equal arc-length fractions one is past C while the other is not, and
//  the chord between them cuts the corner. They are one class all the same.
//
//  y 3 +------------------+
//      |        C .       |
//  2   | S ----' +--+ '-- G
//      |         |XX|     |
//  0   +---------+--+-----+ x
TEST(Deformation, TautPathsRoundTheSameCornerAreDeformable)
{
    const auto si = planarWorld(10, 3, {{4, 0, 5, 2}}, 0.001);
    const auto a = polyline(si, {{0.5, 1.5}, {4, 2.02}, {5, 2.02}, {9.5, 1.5}});
    const auto b = polyline(si, {{0.5, 1.5}, {2, 1.7}, {4, 2.05}, {5, 2.05}, {9.5, 1.5}});
    ASSERT_TRUE(a.check());
    ASSERT_TRUE(b.check());
    EXPECT_EQ(uvdDeformable(a, b, 0.05, never), true);
    EXPECT_EQ(uvdDeformable(b, a, 0.05, never), true);
}

//  Over a wall and steeply down behind it, one path after a zigzag before
//  it: at equal fractions the direct one is on its way down while the
//  other is still on top, and their chord cuts through the wall. Letting
//  the longer one run ahead sees they are one class.
//
//  y 3 +---------------------+
//      |  /\   .--.          |
//    2 | /  \_/|XX|\         |
//      |/      |XX| \____    |
//    0 +-------+--+----------+ x
//      0       4  5          10
TEST(Deformation, EqualFractionsBlockedYetDeformable)
{
    const auto si = planarWorld(10, 3, {{4, 0, 5, 2}}, 0.001);
    const auto direct = polyline(si, {{1, 1}, {4, 2.1}, {5, 2.1}, {5.5, 0.5}, {9, 0.5}});
    const auto zigzag = polyline(si, {{1, 1}, {2, 2.8}, {3, 1.2}, {4, 2.1}, {5, 2.1}, {5.5, 0.5}, {9, 0.5}});
    ASSERT_TRUE(direct.check());
    ASSERT_TRUE(zigzag.check());
    EXPECT_EQ(uvdEqualFractionsFree(direct, zigzag, 0.05, never), false);
    EXPECT_EQ(uvdDeformable(direct, zigzag, 0.05, never), true);
}

//  A wall with two windows: the way through the far window is twice as long
//  as the straight one. Matching each point with one far along the other path
//  would see round the wall on both sides; the classes differ all the same.
//
//  y 10 +--------------------+
//       |   G                |
//     5 |===W1========W2=====|
//       |   S                |
//     0 +--------------------+ x
//           2 3       8 9
TEST(Deformation, PathsThroughDifferentWindowsOfUnequalLengthAreNotDeformable)
{
    const auto si = planarWorld(10, 10, {{0, 4.8, 2, 5.2}, {3, 4.8, 8, 5.2}, {9, 4.8, 10, 5.2}}, 0.001);
    const auto straight = polyline(si, {{2.5, 1}, {2.5, 9}});
    const auto detour = polyline(si, {{2.5, 1}, {8.5, 4}, {8.5, 6}, {2.5, 9}});
    ASSERT_TRUE(straight.check());
    ASSERT_TRUE(detour.check());
    EXPECT_EQ(uvdDeformable(straight, detour, 0.05, never), false);
    EXPECT_EQ(uvdDeformable(detour, straight, 0.05, never), false);
}

TEST(Deformation, AnInterruptedCheckHasNoAnswer)
{
    const auto si = planarWorld(5, 4, {box});
    const auto low = polyline(si, {{0.5, 2}, {1, 0.5}, {4, 0.5}, {4.5, 2}});
    const auto high = polyline(si, {{0.5, 2}, {1.2, 1.2}, {3.8, 1.2}, {4.5, 2}});
    const ompl::base::PlannerTerminationCondition stop([] { return true; });
    EXPECT_EQ(uvdDeformable(low, high, 0.05, stop), std::nullopt);
}

TEST(Deformation, APathAndACopyOfItAreOneClassWhateverItsPoints)
{
    // The path runs through the box (as a discrete validator may let it graze one).
    const auto si = planarWorld(5, 4, {box});
    const auto through = polyline(si, {{0.5, 2}, {2.5, 2}, {4.5, 2}});
    ASSERT_FALSE(si->isValid(through.getState(1)));
    auto copy = through;
    EXPECT_EQ(uvdDeformable(through, copy, 0.05, never), true);
}

TEST(Deformation, ChordsBesideABlockedOneAreTestedFirstWhereItWasBlocked)
{
    // A thin wall a seventh of the way across the vertical chords between
    // two parallel paths: the first blocked chord takes several points to
    // find it (from the chord's middle), every later one a single point.
    const auto si = planarWorld(5, 4, {{1.5, 1.3, 3.5, 1.5}});
    const auto low = polyline(si, {{0.5, 1}, {4.5, 1}});
    const auto high = polyline(si, {{0.5, 3.8}, {4.5, 3.8}});
    const auto before = threadCheckCounts();
    ASSERT_EQ(uvdEqualFractionsFree(low, high, 0.05, never), false);
    const auto first = threadCheckCounts();
    ASSERT_GT(first.states - before.states, 1u);
    ASSERT_EQ(uvdDeformable(low, high, 0.05, never), false);
    const auto after = threadCheckCounts();
    const auto firstChordPoints = first.states - before.states;
    // The walk tests its chords again from the start: its first blocked chord
    // costs what the first pass's did at most, each further one a point.
    EXPECT_LE(after.states - first.states, firstChordPoints + (after.motions - first.motions));
    EXPECT_LT(after.states - first.states, 2 * firstChordPoints);
}

TEST(Deformation, CertifiedHullsGiveTheAnswersOfChordByChordWithFewerMotionChecks)
{
    // The pairs above: on either side of a box, on one side, blocked at
    // equal fractions yet deformable, through different windows. Hulls are
    // tried by the walk and by the chords of equal fractions.
    struct Pair
    {
        std::vector<test::Rect> obstacles;
        std::vector<std::pair<double, double>> a, b;
    };
    const std::vector<Pair> pairs{
        {{box}, {{0.5, 2}, {1, 1}, {4, 1}, {4.5, 2}}, {{0.5, 2}, {1, 3}, {4, 3}, {4.5, 2}}},
        {{box}, {{0.5, 2}, {1, 0.5}, {4, 0.5}, {4.5, 2}}, {{0.5, 2}, {1.2, 1.2}, {3.8, 1.2}, {4.5, 2}}},
        {{{4, 0, 5, 2}},
         {{1, 1}, {4, 2.1}, {5, 2.1}, {5.5, 0.5}, {9, 0.5}},
         {{1, 1}, {2, 2.8}, {3, 1.2}, {4, 2.1}, {5, 2.1}, {5.5, 0.5}, {9, 0.5}}},
        {{{0, 4.8, 2, 5.2}, {3, 4.8, 8, 5.2}, {9, 4.8, 10, 5.2}},
         {{2.5, 1}, {2.5, 9}},
         {{2.5, 1}, {8.5, 4}, {8.5, 6}, {2.5, 9}}},
    };
    std::size_t plainMotions = 0;
    std::size_t certifiedMotions = 0;
    std::size_t hulls = 0;
    for (const auto &pair : pairs)
    {
        const auto plain = planarWorld(10, 10, pair.obstacles, 0.001);
        const auto certified = planarWorld(10, 10, pair.obstacles, 0.001);
        certified->setMotionValidator(std::make_shared<test::RectangleHullValidator>(certified, pair.obstacles));
        const auto before = threadCheckCounts();
        const auto expected = uvdDeformable(polyline(plain, pair.a), polyline(plain, pair.b), 0.05, never);
        const auto middle = threadCheckCounts();
        StatePool pool(certified);
        const auto answer = uvdDeformable(polyline(certified, pair.a), polyline(certified, pair.b), 0.05, never, pool);
        const auto after = threadCheckCounts();
        ASSERT_TRUE(expected.has_value());
        EXPECT_EQ(answer, expected);
        EXPECT_EQ(uvdDeformable(polyline(certified, pair.b), polyline(certified, pair.a), 0.05, never, pool), expected);
        EXPECT_EQ(uvdEqualFractionsFree(polyline(certified, pair.a), polyline(certified, pair.b), 0.05, never, pool),
                  uvdEqualFractionsFree(polyline(plain, pair.a), polyline(plain, pair.b), 0.05, never));
        plainMotions += middle.motions - before.motions;
        certifiedMotions += after.motions - middle.motions;
        hulls += after.hulls - middle.hulls;
    }
    EXPECT_GT(hulls, 0u);
    EXPECT_LT(certifiedMotions, plainMotions / 2);
}

TEST(Deformation, TheWalkCertifiesTheFreePartOfARefusedRunByHalvingIt)
{
    // Two parallel paths with a small box between them near their ends: the
    // hull of all their chords is refused, the walk is stuck at the box, and
    // the chords before it are shown free by a few hulls of halved runs.
    const std::vector<test::Rect> obstacles{{8, 1.8, 8.5, 2.2}};
    const auto plain = planarWorld(10, 4, obstacles, 0.001);
    const auto certified = planarWorld(10, 4, obstacles, 0.001);
    certified->setMotionValidator(std::make_shared<test::RectangleHullValidator>(certified, obstacles));
    const std::vector<std::pair<double, double>> low{{0.5, 1}, {9.5, 1}};
    const std::vector<std::pair<double, double>> high{{0.5, 3}, {9.5, 3}};
    const auto before = threadCheckCounts();
    ASSERT_EQ(uvdDeformable(polyline(plain, low), polyline(plain, high), 0.05, never), false);
    const auto middle = threadCheckCounts();
    StatePool pool(certified);
    EXPECT_EQ(uvdDeformable(polyline(certified, low), polyline(certified, high), 0.05, never, pool), false);
    const auto after = threadCheckCounts();
    // Chord by chord, the walk asks some 150 chords before the box.
    ASSERT_GT(middle.motions - before.motions, 150u);
    EXPECT_LT(after.motions - middle.motions, 30u);
    EXPECT_LT(after.hulls - middle.hulls, 15u);
}

TEST(Deformation, TheWalkTakesEveryChordOfEqualFractionsWhenAllAreFree)
{
    // Two parallel paths with nothing between them: the walk goes along the
    // chords of equal fractions, one certificate for the run, no motion
    // check. With a box between two others it is stuck.
    const std::vector<test::Rect> obstacles{{8, 1.8, 8.5, 2.2}};
    const auto si = planarWorld(10, 6, obstacles, 0.001);
    si->setMotionValidator(std::make_shared<test::RectangleHullValidator>(si, obstacles));
    const auto low = polyline(si, {{0.5, 1}, {9.5, 1}});
    const auto high = polyline(si, {{0.5, 3}, {9.5, 3}});
    const auto top = polyline(si, {{0.5, 4}, {9.5, 4}});
    StatePool pool(si);
    ASSERT_EQ(uvdEqualFractionsFree(high, top, 0.05, never, pool), true);
    const auto before = threadCheckCounts();
    EXPECT_EQ(uvdDeformable(high, top, 0.05, never, pool), true);
    const auto after = threadCheckCounts();
    EXPECT_EQ(after.motions - before.motions, 0u);
    EXPECT_EQ(after.hulls - before.hulls, 1u);
    EXPECT_EQ(uvdEqualFractionsFree(low, high, 0.05, never, pool), false);
    EXPECT_EQ(uvdDeformable(low, high, 0.05, never, pool), false);
}
