#include "pipeline/PathFiltering.h"

#include "TestWorlds.h"
#include "pipeline/CheckCounts.h"
#include "pipeline/Deformation.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

using namespace ctopprm;

namespace
{
    FilterSettings filter(double kappaS, double uvdResolution)
    {
        FilterSettings f;
        f.kappaS = kappaS;
        f.uvdResolution = uvdResolution;
        return f;
    }

    const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();

    //  y
    //  6 +------------------------+
    //    |   high ..........      |
    //  4 |  .             .       |
    //    | /  +--------+   \      |
    //  3 S    |   X    |    G     |
    //    | \  +--------+   /      |
    //  2 |  '  low (two copies) ' |
    //  0 +------------------------+ x
    //    0    2        6    8
    ompl::base::SpaceInformationPtr world(std::shared_ptr<ompl::base::RealVectorStateSpace> space = {})
    {
        return test::planarWorld(8, 6, {{2, 2.5, 6, 3.5}}, 0.0005, std::move(space));
    }

    /// Below X, close to it.
    ompl::geometric::PathGeometric lowShortPath(const ompl::base::SpaceInformationPtr &si)
    {
        return test::polyline(si, {{1, 3}, {1.8, 2.2}, {6.2, 2.2}, {7, 3}});
    }

    /// Below X, far from it.
    ompl::geometric::PathGeometric lowLongPath(const ompl::base::SpaceInformationPtr &si)
    {
        return test::polyline(si, {{1, 3}, {1.5, 0.5}, {6.5, 0.5}, {7, 3}});
    }

    /// Above X.
    ompl::geometric::PathGeometric highPath(const ompl::base::SpaceInformationPtr &si)
    {
        return test::polyline(si, {{1, 3}, {1.8, 4.5}, {6.2, 4.5}, {7, 3}});
    }

    /// Expects \p kept to have the lengths of \p expected, in order.
    void expectLengths(const std::vector<ompl::geometric::PathGeometric> &kept,
                       const std::vector<ompl::geometric::PathGeometric> &expected)
    {
        ASSERT_EQ(kept.size(), expected.size());
        for (std::size_t i = 0; i < kept.size(); ++i)
            EXPECT_NEAR(kept[i].length(), expected[i].length(), 1e-12) << "path " << i;
    }

    /// keepDistinct(\p paths) at Delta d = 0.05, expected to keep paths of
    /// the lengths of \p expected; returns the UVD checks it made.
    double checksKeeping(const std::vector<ompl::geometric::PathGeometric> &paths,
                         const std::vector<ompl::geometric::PathGeometric> &expected)
    {
        PlannerStatistics statistics;
        expectLengths(keepDistinct(paths, 0.05, never, statistics), expected);
        return statistics[Statistic::uvdChecks];
    }
} // namespace

TEST(PathFiltering, PrunesPathsLongerThanKappaSTimesTheShortest)
{
    const auto si = world();
    std::vector<ompl::geometric::PathGeometric> paths{test::polyline(si, {{0, 0}, {4, 0}}),
                                                      test::polyline(si, {{0, 0}, {2, 0}, {4, 0}}),
                                                      test::polyline(si, {{0, 0}, {2, 1.5}, {4, 0}})};
    pruneLong(paths, 1.2);
    ASSERT_EQ(paths.size(), 2u); // lengths 4, 4 kept; 5 > 4.8 dropped
    for (const auto &p : paths)
        EXPECT_NEAR(p.length(), 4.0, 1e-12);
}

TEST(PathFiltering, KeepsTheShortestOfEachClass)
{
    const auto si = world();
    const auto lowLong = lowLongPath(si);
    const auto lowShort = lowShortPath(si);
    const auto high = highPath(si);
    // lowShort is checked against nothing, high against lowShort, lowLong against lowShort only.
    EXPECT_EQ(checksKeeping({lowLong, high, lowShort}, {lowShort, high}), 2.0);
}

TEST(PathFiltering, AsksOnlyTheNearestKeptPathsItIsToldTo)
{
    //  y
    //  7 +   high    +     three classes round two boxes: middle is
    //  6 | +-------+ |     kept, then low (asked against middle), then
    //  5 | +-------+ |     high: against middle and low, or middle alone
    //  4 S   middle  G     (its nearest) when told to ask one
    //  3 | +-------+ |
    //  2 | +-------+ |
    //  1 +   low     +
    //    0 2       6 8
    const auto si = test::planarWorld(8, 8, {{2, 2, 6, 3}, {2, 5, 6, 6}}, 0.0005);
    const auto middle = test::polyline(si, {{1, 4}, {7, 4}});
    const auto low = test::polyline(si, {{1, 4}, {1.5, 1}, {6.5, 1}, {7, 4}});
    const auto high = test::polyline(si, {{1, 4}, {1.5, 7}, {6.5, 7}, {7, 4}});
    for (const std::size_t walkNearest : {everyKept, std::size_t{1}})
    {
        PlannerStatistics statistics;
        const auto kept = keepDistinct({high, low, middle}, 0.05, never, statistics, walkNearest);
        ASSERT_EQ(kept.size(), 3u);
        EXPECT_NEAR(kept[0].length(), 6.0, 1e-12);
        EXPECT_EQ(statistics[Statistic::uvdChecks], walkNearest == 1 ? 2.0 : 3.0) << "walkNearest " << walkNearest;
    }
}

TEST(PathFiltering, ACandidateIsAskedOfTheKeptPathNearestIt)
{
    // The boxes of AsksOnlyTheNearestKeptPathsItIsToldTo, and a second path
    // above them: shortest first, middle and highNear are kept, low is asked
    // of middle (its nearest) and kept, and high of highNear (its nearest,
    // not middle), into which it deforms. In OMPL's R^2 the profiles'
    // distances are summed inline; in a subclass of it, the space measures.
    class Subclassed : public ompl::base::RealVectorStateSpace
    {
    public:
        Subclassed() : RealVectorStateSpace(2) {}
    };
    for (const bool subclassed : {false, true})
    {
        const auto si = test::planarWorld(8, 8, {{2, 2, 6, 3}, {2, 5, 6, 6}}, 0.0005,
                                          subclassed ? std::make_shared<Subclassed>() : nullptr);
        const auto middle = test::polyline(si, {{1, 4}, {7, 4}});
        const auto highNear = test::polyline(si, {{1, 4}, {2, 6.8}, {6, 6.8}, {7, 4}});
        const auto low = test::polyline(si, {{1, 4}, {1.5, 1}, {6.5, 1}, {7, 4}});
        const auto high = test::polyline(si, {{1, 4}, {1.5, 7}, {6.5, 7}, {7, 4}});
        PlannerStatistics statistics;
        const auto kept = keepDistinct({high, low, highNear, middle}, 0.05, never, statistics, 1);
        ASSERT_EQ(kept.size(), 3u) << (subclassed ? "subclassed space" : "R^2");
        EXPECT_NEAR(kept[1].length(), highNear.length(), 1e-12);
        EXPECT_EQ(statistics[Statistic::uvdChecks], 3.0);
    }
}

TEST(PathFiltering, ACopyJoinsWhatItsFirstTwinJoinedUnasked)
{
    const auto si = world();
    const auto lowLong = lowLongPath(si);
    const auto lowShort = lowShortPath(si);
    const auto high = highPath(si);
    // A copy of a kept path joins it: high is checked against lowShort only.
    EXPECT_EQ(checksKeeping({lowShort, high, lowShort, high}, {lowShort, high}), 1.0);
    // A copy of a path that joined a class joins it: high and lowLong against lowShort.
    EXPECT_EQ(checksKeeping({lowLong, high, lowShort, lowLong}, {lowShort, high}), 2.0);
}

TEST(PathFiltering, ACopyWithANewClassKeptSinceItsTwinIsAskedAgain)
{
    const auto si = world();
    // Mirror images about y = 3: one length, two classes.
    const auto low = lowShortPath(si);
    const auto high = test::polyline(si, {{1, 3}, {1.8, 3.8}, {6.2, 3.8}, {7, 3}});
    ASSERT_EQ(low.length(), high.length());
    PlannerStatistics statistics;
    const auto kept = keepDistinct({low, high, low}, 0.05, never, statistics);
    ASSERT_EQ(kept.size(), 2u);
    EXPECT_EQ(uvdDeformable(kept[0], kept[1], 0.05, never), false);
    // high against low, then the copy of low against low.
    EXPECT_EQ(statistics[Statistic::uvdChecks], 2.0);
}

TEST(PathFiltering, InASpaceWithoutASerializationEveryCopyIsAsked)
{
    // OMPL's default serialization is empty: no two states could be told apart by it.
    class Unserialized : public ompl::base::RealVectorStateSpace
    {
    public:
        Unserialized() : RealVectorStateSpace(2) {}
        unsigned int getSerializationLength() const override { return 0; }
        void serialize(void *, const ompl::base::State *) const override {}
    };
    const auto si = world(std::make_shared<Unserialized>());
    const auto low = lowShortPath(si);
    const auto high = highPath(si);
    EXPECT_EQ(checksKeeping({low, high, low, high}, {low, high}), 3.0);
}

TEST(PathFiltering, ExactCopiesAreDroppedOnceShortened)
{
    // Raw paths that shorten to one path (here copies) go on as one.
    const auto si = world();
    const auto low = lowShortPath(si);
    const auto high = highPath(si);
    std::vector<std::size_t> shortenedCounts;
    const PathsObserver observer = [&](PathStage stage, unsigned int, const auto &paths) {
        if (stage == PathStage::shortened)
            shortenedCounts.push_back(paths.size());
    };
    PlannerStatistics statistics;
    const auto kept = filterPaths({low, high, low, high}, filter(1.5, 0.05), never, statistics, observer);
    EXPECT_EQ(shortenedCounts, (std::vector<std::size_t>{2, 2}));
    ASSERT_EQ(kept.size(), 2u);
    EXPECT_EQ(uvdDeformable(kept[0], kept[1], 0.05, never), false);
    // high against low in each round.
    EXPECT_EQ(statistics[Statistic::uvdChecks], 2.0);
}

TEST(PathFiltering, ReturnsDistinctSortedShortenedPathsWithinKappaS)
{
    const auto si = world();
    std::vector<ompl::geometric::PathGeometric> raw{
        test::polyline(si, {{1, 3}, {1, 5.5}, {7, 5.5}, {7, 3}}),
        test::polyline(si, {{1, 3}, {1.5, 0.5}, {6.5, 0.5}, {7, 3}}),
        test::polyline(si, {{1, 3}, {1.5, 1}, {4, 0.2}, {6.5, 1}, {7, 3}}),
        // a loop around the box: far longer than kappa_s x the shortest once shortened
        test::polyline(si, {{1, 3}, {1, 5.5}, {7, 5.5}, {7, 0.5}, {1, 0.5}, {1, 2}, {6.5, 2}, {7, 3}})};
    for (const auto &p : raw)
        ASSERT_TRUE(p.check());
    PlannerStatistics statistics;
    const auto result = filterPaths(raw, filter(1.5, 0.05), never, statistics);
    ASSERT_EQ(result.size(), 2u);
    EXPECT_LE(result[0].length(), result[1].length());
    EXPECT_LE(result[1].length(), 1.5 * result[0].length());
    EXPECT_EQ(uvdDeformable(result[0], result[1], 0.05, never), false);
    for (const auto &p : result)
    {
        EXPECT_TRUE(p.check());
        EXPECT_EQ(test::xy(p.getState(0)), std::make_pair(1.0, 3.0));
        EXPECT_EQ(test::xy(p.getState(static_cast<unsigned int>(p.getStateCount() - 1))), std::make_pair(7.0, 3.0));
    }
}

TEST(PathFiltering, AValidatorsExceptionLeavesTheRawPathsWhole)
{
    // The first round's pulls share their states with the raw paths and with
    // each other: under AddressSanitizer a path freeing one it shares, as
    // the exception unwinds, is a double free; here the raw paths read
    // afterwards must be whole. The limits reach every step of both rounds.
    const auto si = world();
    const std::vector<ompl::geometric::PathGeometric> raw{
        test::polyline(si, {{1, 3}, {1, 5.5}, {7, 5.5}, {7, 3}}),
        test::polyline(si, {{1, 3}, {1.5, 0.5}, {6.5, 0.5}, {7, 3}}),
        test::polyline(si, {{1, 3}, {1.5, 1}, {4, 0.2}, {6.5, 1}, {7, 3}}),
        test::polyline(si, {{1, 3}, {1, 5.5}, {7, 5.5}, {7, 0.5}, {1, 0.5}, {1, 2}, {6.5, 2}, {7, 3}})};
    std::vector<double> lengths;
    for (const auto &p : raw)
        lengths.push_back(p.length());
    PlannerStatistics statistics;
    const auto motions = [&] {
        const auto before = threadCheckCounts().motions;
        filterPaths(raw, filter(1.5, 0.05), never, statistics);
        return static_cast<int>(threadCheckCounts().motions - before);
    }();
    ASSERT_GT(motions, 20);
    for (int limit = 1; limit <= motions; limit += std::max(1, motions / 16))
    {
        SCOPED_TRACE(limit);
        si->setMotionValidator(std::make_shared<test::ThrowingMotionValidator>(si, limit));
        EXPECT_THROW(filterPaths(raw, filter(1.5, 0.05), never, statistics), std::runtime_error);
        for (std::size_t i = 0; i < raw.size(); ++i)
            EXPECT_EQ(raw[i].length(), lengths[i]);
    }
}

TEST(PathFiltering, ReturnsNothingUnfinishedWhenStoppedAtOnce)
{
    const auto si = world();
    const auto stop = ompl::base::PlannerTerminationCondition([] { return true; });
    PlannerStatistics statistics;
    EXPECT_TRUE(
        filterPaths({test::polyline(si, {{1, 3}, {1, 5.5}, {7, 5.5}, {7, 3}})}, filter(1.5, 0.05), stop, statistics)
            .empty());
}

TEST(PathFiltering, MergeClassesAddsNewClassesAndKeepsTheShorterPathOfAKnownOne)
{
    const auto si = world();
    const auto lowLong = lowLongPath(si);
    const auto lowShort = lowShortPath(si);
    const auto high = highPath(si);
    PlannerStatistics statistics;
    std::vector<double> reported;
    const auto merged = mergeClasses({lowLong}, {high, lowShort}, filter(2.0, 0.05), never, statistics,
                                     [&](const auto &p) { reported.push_back(p.length()); });
    ASSERT_EQ(merged.size(), 2u);
    EXPECT_NEAR(merged[0].length(), lowShort.length(), 1e-12) << "the shorter path of the low class replaces it";
    EXPECT_NEAR(merged[1].length(), high.length(), 1e-12);
    ASSERT_EQ(reported.size(), 1u) << "only the high class is new";
    EXPECT_NEAR(reported[0], high.length(), 1e-12);
    // Each found path is checked against the one earlier class only.
    EXPECT_EQ(statistics[Statistic::uvdChecks], 2.0);
}

TEST(PathFiltering, MergeClassesPrunesToKappaSOfTheNewShortest)
{
    const auto si = world();
    const auto lowShort = lowShortPath(si);
    const auto highDetour = test::polyline(si, {{1, 3}, {1, 5.8}, {7, 5.8}, {7, 3}});
    PlannerStatistics statistics;
    // The detour (11.6) is within 1.5 x itself but not of the low path (about 6.3) found later.
    const auto merged = mergeClasses({highDetour}, {lowShort}, filter(1.5, 0.05), never, statistics, {});
    ASSERT_EQ(merged.size(), 1u);
    EXPECT_NEAR(merged[0].length(), lowShort.length(), 1e-12);
}

TEST(PathFiltering, TheFirstRoundPrunesWithSlackAndTheSecondAtKappaS)
{
    //  A block from y = 2.5 to 4.5 and start and goal at y = 3: below it a
    //  taut path of length 6.25, above it one of 7.61, 1.22x as long. With
    //  kappa_s 1.15 the first round (1.15 x 1.1 = 1.265) keeps both, the
    //  second drops the upper one.
    const auto si = test::planarWorld(8, 6, {{2, 2.5, 6, 4.5}}, 0.0005);
    const auto low = test::polyline(si, {{1, 3}, {2, 2.45}, {6, 2.45}, {7, 3}});
    const auto high = test::polyline(si, {{1, 3}, {2, 4.55}, {6, 4.55}, {7, 3}});
    std::vector<std::size_t> prunedCounts;
    const PathsObserver observer = [&](PathStage stage, unsigned int, const auto &paths) {
        if (stage == PathStage::pruned)
            prunedCounts.push_back(paths.size());
    };
    PlannerStatistics statistics;
    const auto kept = filterPaths({high, low}, filter(1.15, 0.01), never, statistics, observer);
    EXPECT_EQ(prunedCounts, (std::vector<std::size_t>{2, 1}));
    ASSERT_EQ(kept.size(), 1u);
    EXPECT_LT(kept[0].length(), 6.3);
}

TEST(PathFiltering, StoppedInTheSecondRoundItStillPrunesAtKappaS)
{
    // The world of the test above; the time runs out once the first round
    // has kept both paths, the upper one within its slack only.
    const auto si = test::planarWorld(8, 6, {{2, 2.5, 6, 4.5}}, 0.0005);
    const auto low = test::polyline(si, {{1, 3}, {2, 2.45}, {6, 2.45}, {7, 3}});
    const auto high = test::polyline(si, {{1, 3}, {2, 4.55}, {6, 4.55}, {7, 3}});
    bool firstRoundDone = false;
    const PathsObserver observer = [&](PathStage stage, unsigned int round, const auto &paths) {
        if (stage == PathStage::distinct && round == 1)
        {
            EXPECT_EQ(paths.size(), 2u);
            firstRoundDone = true;
        }
    };
    const ompl::base::PlannerTerminationCondition stop([&] { return firstRoundDone; });
    PlannerStatistics statistics;
    const auto kept = filterPaths({high, low}, filter(1.15, 0.01), stop, statistics, observer);
    ASSERT_TRUE(firstRoundDone);
    ASSERT_EQ(kept.size(), 1u);
    EXPECT_LT(kept[0].length(), 6.3);
}

TEST(PathFiltering, KeepsAClassThePullAloneLeavesBeyondKappaS)
{
    // The short class goes up through both right-hand tunnels; the long one
    // turns back under the upper wall to its left tunnel and is 1.87x the
    // short one once tight, but the pull alone leaves it 2.02x
    // (PathShortening.TighteningCutsTheCornerThePullCannotSeePast).
    const auto si = test::tunnelWalls(true);
    const auto shortRaw = test::polyline(si, {{2, 1}, {15.5, 5.5}, {15.5, 8}, {17, 10.5}, {17, 13}, {18, 15}});
    const auto longRaw = test::polyline(si, {{2, 1}, {16.8, 5}, {17.12, 7.42}, {2.33, 9.34}, {1.11, 12.32}, {18, 15}});
    ASSERT_TRUE(shortRaw.check());
    ASSERT_TRUE(longRaw.check());
    PlannerStatistics statistics;
    const auto kept = filterPaths({longRaw, shortRaw}, filter(1.9, 0.05), never, statistics);
    ASSERT_EQ(kept.size(), 2u);
    EXPECT_LE(kept[1].length(), 1.9 * kept[0].length());
    for (const auto &p : kept)
        EXPECT_TRUE(p.check());
    // The long path still passes the upper wall's left tunnel.
    bool leftTunnel = false;
    for (unsigned int i = 0; i < kept[1].getStateCount(); ++i)
        leftTunnel = leftTunnel || test::xy(kept[1].getState(i)).first < 4;
    EXPECT_TRUE(leftTunnel);
}
