#include <ctopprm/CTopPRM.h>
#include <ctopprm/PlannerDataProperties.h>

#include "TestWorlds.h"
#include "pipeline/Deformation.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Time.h>

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <set>

using namespace ctopprm;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /// test::blockProblem() with a seeded CTopPRM.
    og::SimpleSetupPtr blockWorld(unsigned int seed)
    {
        auto ss = test::blockProblem();
        auto planner = std::make_shared<CTopPRM>(ss->getSpaceInformation());
        planner->params().setParam("seed", std::to_string(seed));
        planner->params().setParam("samples", "300");
        planner->params().setParam("uvd_resolution", "0.05");
        ss->setPlanner(planner);
        return ss;
    }

    std::vector<og::PathGeometric> solutions(const og::SimpleSetup &ss)
    {
        std::vector<og::PathGeometric> paths;
        for (const auto &s : ss.getProblemDefinition()->getSolutions())
            paths.push_back(*s.path_->as<og::PathGeometric>());
        return paths;
    }

    std::vector<std::vector<double>> values(const og::PathGeometric &p)
    {
        std::vector<std::vector<double>> v;
        for (std::size_t i = 0; i < p.getStateCount(); ++i)
        {
            std::vector<double> reals;
            p.getSpaceInformation()->getStateSpace()->copyToReals(reals, p.getState(static_cast<unsigned int>(i)));
            v.push_back(reals);
        }
        return v;
    }

    void expectDistinctValidPaths(const og::SimpleSetup &ss, double kappaS)
    {
        const auto paths = solutions(ss);
        ASSERT_FALSE(paths.empty());
        const auto si = ss.getSpaceInformation();
        const auto *start = ss.getProblemDefinition()->getStartState(0);
        const auto goal = ss.getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
        for (std::size_t i = 0; i < paths.size(); ++i)
        {
            EXPECT_TRUE(paths[i].check()) << "path " << i;
            EXPECT_TRUE(si->equalStates(paths[i].getState(0), start));
            EXPECT_TRUE(
                si->equalStates(paths[i].getState(static_cast<unsigned int>(paths[i].getStateCount() - 1)), goal));
            if (i > 0)
                EXPECT_LE(paths[i - 1].length(), paths[i].length());
            EXPECT_LE(paths[i].length(), kappaS * paths[0].length() + 1e-9);
            for (std::size_t j = 0; j < i; ++j)
                EXPECT_EQ(uvdDeformable(paths[i], paths[j], 0.05, ob::plannerNonTerminatingCondition()), false)
                    << "paths " << j << " and " << i;
        }
        EXPECT_DOUBLE_EQ(ss.getSolutionPath().length(), paths[0].length());
    }
} // namespace

TEST(CTopPRM, FindsBothWaysAroundABlockInSimpleSetup)
{
    auto ss = blockWorld(1);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(ss->getProblemDefinition()->getSolutionCount(), 2u);
    expectDistinctValidPaths(*ss, 1.5);
}

namespace
{
    //  y
    //  6 +----------------------------+
    //    |      +--+      +--+        |   three blocks across the way: eight
    //  3 S      |  |  +--+|  |        G   classes, of which a 40-sample
    //    |      +--+  |  |+--+        |   roadmap finds only some
    //  0 +------------+--+------------+ x
    og::SimpleSetupPtr threeBlocks(unsigned int seed, unsigned int anytime)
    {
        auto ss = std::make_shared<og::SimpleSetup>(
            test::planarWorld(12, 6, {{3, 2, 4, 4.5}, {5.5, 1.5, 6.5, 3.8}, {8, 2.2, 9, 4.2}}, 0.02));
        const auto ends = test::polyline(ss->getSpaceInformation(), {{0.5, 3}, {11.5, 3}});
        ob::ScopedState<> start(ss->getStateSpace(), ends.getState(0));
        ob::ScopedState<> goal(ss->getStateSpace(), ends.getState(1));
        ss->setStartAndGoalStates(start, goal);
        auto planner = std::make_shared<CTopPRM>(ss->getSpaceInformation());
        CTopPRMSettings settings;
        settings.seed = seed;
        settings.samples = 40;
        settings.kappaS = 3.0;
        settings.kappaP = 2.0;
        settings.maxRawPaths = 50;
        settings.uvdResolution = 0.05;
        settings.anytime = anytime;
        // Rounds, not time, bound the anytime runs: the same on any machine.
        settings.maxRounds = 5;
        planner->setSettings(settings);
        ss->setPlanner(planner);
        return ss;
    }
} // namespace

TEST(CTopPRM, AnytimeRoundsFindMoreClassesAndReportEachNewOne)
{
    std::size_t onePass = 0, anytime = 0;
    for (unsigned int seed = 1; seed <= 4; ++seed)
    {
        SCOPED_TRACE(seed);
        auto single = threeBlocks(seed, 0);
        ASSERT_EQ(single->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        onePass += single->getProblemDefinition()->getSolutionCount();
        expectDistinctValidPaths(*single, 3.0);

        auto ss = threeBlocks(seed, 1);
        std::size_t reported = 0;
        ss->getProblemDefinition()->setIntermediateSolutionCallback(
            [&](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost &) {
                EXPECT_GE(states.size(), 2u);
                ++reported;
            });
        ASSERT_EQ(ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
        const auto &statistics = dynamic_cast<const CTopPRM &>(*ss->getPlanner()).statistics();
        EXPECT_EQ(statistics[Statistic::rounds], 5.0);
        EXPECT_EQ(statistics[Statistic::roadmapVertices], 5 * 40.0) << "each round adds samples vertices";
        const auto count = ss->getProblemDefinition()->getSolutionCount();
        anytime += count;
        EXPECT_GE(reported, count) << "every class returned was reported when it appeared";
        expectDistinctValidPaths(*ss, 3.0);
    }
    EXPECT_GT(anytime, onePass);
}

namespace
{
    //  y
    //  8 +-----||------||-----+   two walls: A at x = 4 with gaps at y = 1.5
    //    |     ||      ||     |   and 6.5, B at x = 8 with gaps at 1.5, 4 and
    //  4 S     ||            G    6.5: six classes, the longest 1.22x the
    //    |             ||     |   shortest
    //  0 +-----||------||-----+ x
    //    0      4       8     12
    og::SimpleSetupPtr staggeredWalls(const CTopPRMSettings &settings)
    {
        auto ss = std::make_shared<og::SimpleSetup>(test::planarWorld(12, 8,
                                                                      {{3.9, 0, 4.1, 1.2},
                                                                       {3.9, 1.8, 4.1, 6.2},
                                                                       {3.9, 6.8, 4.1, 8},
                                                                       {7.9, 0, 8.1, 1.2},
                                                                       {7.9, 1.8, 8.1, 3.7},
                                                                       {7.9, 4.3, 8.1, 6.2},
                                                                       {7.9, 6.8, 8.1, 8}},
                                                                      0.01));
        const auto ends = test::polyline(ss->getSpaceInformation(), {{1, 4}, {11, 4}});
        ob::ScopedState<> start(ss->getStateSpace(), ends.getState(0));
        ob::ScopedState<> goal(ss->getStateSpace(), ends.getState(1));
        ss->setStartAndGoalStates(start, goal);
        auto planner = std::make_shared<CTopPRM>(ss->getSpaceInformation());
        planner->setSettings(settings);
        ss->setPlanner(planner);
        return ss;
    }

    /// The gaps a path crosses walls A and B through, "A<i> B<j>", or "" when it crosses either more than once.
    std::string gapsPassed(const og::PathGeometric &path)
    {
        std::string label;
        for (const double wall : {4.0, 8.0})
        {
            int crossings = 0;
            double y = 0;
            for (unsigned int i = 0; i + 1 < path.getStateCount(); ++i)
            {
                const auto [x0, y0] = test::xy(path.getState(i));
                const auto [x1, y1] = test::xy(path.getState(i + 1));
                if ((x0 - wall) * (x1 - wall) < 0 || (x1 == wall && x0 != wall))
                {
                    ++crossings;
                    y = y0 + (y1 - y0) * (wall - x0) / (x1 - x0);
                }
            }
            if (crossings != 1)
                return "";
            label += (wall == 4.0 ? "A" : " B") + std::to_string(y < 2.5 ? 0 : y < 5.5 ? 1 : 2);
        }
        return label;
    }
} // namespace

TEST(CTopPRM, FindsEverySixClassesOfStaggeredWallsInAnytimeRounds)
{
    // A fixed number of rounds: the same paths for a seed whatever the machine.
    CTopPRMSettings settings;
    settings.kappaS = 1.3;
    settings.uvdResolution = 0.1;
    settings.samples = 200;
    settings.maxRawPaths = 100;
    settings.anytime = 1;
    settings.maxRounds = 5;
    std::map<std::string, int> found;
    const int seeds = 20;
    for (unsigned int seed = 1; seed <= seeds; ++seed)
    {
        settings.seed = seed;
        auto ss = staggeredWalls(settings);
        ASSERT_EQ(ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(dynamic_cast<const CTopPRM &>(*ss->getPlanner()).statistics()[Statistic::rounds], 5.0);
        std::set<std::string> labels;
        for (const auto &p : solutions(*ss))
            labels.insert(gapsPassed(p));
        for (const auto &label : labels)
            ++found[label];
    }
    for (const auto *label : {"A0 B0", "A0 B1", "A0 B2", "A2 B0", "A2 B1", "A2 B2"})
        EXPECT_GE(found[label], 19) << label << " found in " << found[label] << " of " << seeds << " seeds";
}

TEST(CTopPRM, SameSeedGivesTheSamePathsBitForBit)
{
    auto a = blockWorld(9);
    auto b = blockWorld(9);
    ASSERT_TRUE(a->solve(5.0));
    ASSERT_TRUE(b->solve(5.0));
    const auto pa = solutions(*a);
    const auto pb = solutions(*b);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i)
        EXPECT_EQ(values(pa[i]), values(pb[i]));
    // And again with the same planner after clear().
    a->clear();
    ASSERT_TRUE(a->solve(5.0));
    const auto again = solutions(*a);
    ASSERT_EQ(again.size(), pa.size());
    for (std::size_t i = 0; i < pa.size(); ++i)
        EXPECT_EQ(values(again[i]), values(pa[i]));
}

TEST(CTopPRM, SolvesTwiceAndTakesANewQuery)
{
    auto ss = blockWorld(2);
    ASSERT_TRUE(ss->solve(5.0));
    ASSERT_TRUE(ss->solve(5.0));
    const auto ends = test::polyline(ss->getSpaceInformation(), {{5, 0.5}, {5, 5.5}});
    ob::ScopedState<> start(ss->getStateSpace(), ends.getState(0));
    ob::ScopedState<> goal(ss->getStateSpace(), ends.getState(1));
    ss->setStartAndGoalStates(start, goal);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    for (const auto &p : solutions(*ss))
        EXPECT_EQ(test::xy(p.getState(0)), std::make_pair(5.0, 0.5));
    ss->getPlanner()->clearQuery();
    ss->getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    expectDistinctValidPaths(*ss, 1.5);
}

TEST(CTopPRM, HonoursAOneMillisecondLimit)
{
    auto ss = blockWorld(3);
    ss->getPlanner()->params().setParam("samples", "1000000");
    ss->setup();
    const auto began = ompl::time::now();
    const auto status = ss->solve(0.001);
    const double seconds = ompl::time::seconds(ompl::time::now() - began);
    // Generous for a loaded 2-core machine; unbounded, a million samples take minutes.
    EXPECT_LT(seconds, 0.25);
    EXPECT_TRUE(status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::EXACT_SOLUTION);
    if (status == ob::PlannerStatus::EXACT_SOLUTION)
        expectDistinctValidPaths(*ss, 1.5);
}

TEST(CTopPRM, TimesOutWhenTheGoalIsWalledOff)
{
    auto ss = std::make_shared<og::SimpleSetup>(test::planarWorld(10, 6, {{4, -1, 5, 7}}));
    const auto ends = test::polyline(ss->getSpaceInformation(), {{1, 3}, {9, 3}});
    ss->setStartAndGoalStates(ob::ScopedState<>(ss->getStateSpace(), ends.getState(0)),
                              ob::ScopedState<>(ss->getStateSpace(), ends.getState(1)));
    ss->setPlanner(std::make_shared<CTopPRM>(ss->getSpaceInformation()));
    EXPECT_EQ(ss->solve(0.3), ob::PlannerStatus::TIMEOUT);
    EXPECT_EQ(ss->getProblemDefinition()->getSolutionCount(), 0u);
}

TEST(CTopPRM, ReportsInvalidStartAndGoal)
{
    auto ss = blockWorld(1);
    const auto inside = test::polyline(ss->getSpaceInformation(), {{5, 3}, {9.5, 3}, {0.5, 3}});
    ss->setStartAndGoalStates(ob::ScopedState<>(ss->getStateSpace(), inside.getState(0)),
                              ob::ScopedState<>(ss->getStateSpace(), inside.getState(1)));
    EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_START);
    ss->setStartAndGoalStates(ob::ScopedState<>(ss->getStateSpace(), inside.getState(2)),
                              ob::ScopedState<>(ss->getStateSpace(), inside.getState(0)));
    EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_GOAL);
}

namespace
{
    class RightHalf : public ob::GoalRegion
    {
    public:
        using ob::GoalRegion::GoalRegion;
        double distanceGoal(const ob::State *s) const override { return std::max(0.0, 8.0 - test::xy(s).first); }
    };
} // namespace

TEST(CTopPRM, RejectsAGoalItCannotSample)
{
    auto ss = blockWorld(1);
    ss->setGoal(std::make_shared<RightHalf>(ss->getSpaceInformation()));
    EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
}

TEST(CTopPRM, DeclaresEverySettingAsAParameter)
{
    CTopPRM planner(test::planarWorld(1, 1, {}));
    for (const auto &name : settingNames<CTopPRMSettings>())
        EXPECT_TRUE(planner.params().hasParam(name)) << name;
    EXPECT_TRUE(planner.params().setParam("kappa_p", "2.5"));
    EXPECT_DOUBLE_EQ(planner.settings().kappaP, 2.5);
    EXPECT_FALSE(planner.params().setParam("kappa_s", "0.2"));
    EXPECT_DOUBLE_EQ(planner.settings().kappaS, 1.5);
    CTopPRMSettings bad;
    bad.kappaS = 0.2;
    EXPECT_THROW(planner.setSettings(bad), std::invalid_argument);
    planner.params().setParam("min_clusters", "12");
    EXPECT_THROW(planner.setup(), ompl::Exception);
}

TEST(CTopPRM, PlannerDataHoldsTheClusteredRoadmapAndTheClusterGraph)
{
    auto ss = blockWorld(4);
    ASSERT_TRUE(ss->solve(5.0));
    ob::PlannerData data(ss->getSpaceInformation());
    ss->getPlanner()->getPlannerData(data);
    const auto &planner = *ss->getPlanner()->as<CTopPRM>();
    const auto stats = planner.statistics();
    EXPECT_EQ(data.numVertices(), stats[Statistic::roadmapVertices]);
    EXPECT_EQ(data.numEdges(), 2 * stats[Statistic::roadmapEdges]);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
    const auto centroids = parseIndexList(data.properties, property::centroidVertices);
    ASSERT_EQ(centroids.size(), stats[Statistic::clusters]);
    EXPECT_GE(stats[Statistic::clusters], planner.settings().minClusters);
    EXPECT_LE(stats[Statistic::clusters], planner.settings().maxClusters);
    for (std::size_t c = 0; c < centroids.size(); ++c)
        EXPECT_EQ(data.getVertex(centroids[c]).getTag(), static_cast<int>(c));
    for (unsigned int v = 0; v < data.numVertices(); ++v)
        EXPECT_LT(data.getVertex(v).getTag(), static_cast<int>(stats[Statistic::clusters]));
    const auto edges = parseIndexList(data.properties, property::clusterGraphEdges);
    EXPECT_EQ(edges.size() % 2, 0u);
    EXPECT_GE(edges.size() / 2, stats[Statistic::clusters] - 1);
    EXPECT_EQ(std::stod(data.properties.at("distinct paths INTEGER")), stats[Statistic::distinctPaths]);
    EXPECT_GT(stats[Statistic::uvdChecks], 0.0);
    EXPECT_GT(stats[Statistic::roadmapMs], 0.0);
}

TEST(CTopPRM, PlansInSE2WithALambdaValidityChecker)
{
    //  The block world with a heading: a car-shaped point that only cares
    //  about its position; SE(2) distance adds the heading difference.
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, 0);
    bounds.setHigh(0, 10);
    bounds.setLow(1, 0);
    bounds.setHigh(1, 6);
    space->setBounds(bounds);
    // One above the block, one below: the mean height of their interior states.
    auto above = [](const og::PathGeometric &p) {
        double y = 0;
        for (std::size_t i = 1; i + 1 < p.getStateCount(); ++i)
            y += p.getState(static_cast<unsigned int>(i))->as<ob::SE2StateSpace::StateType>()->getY();
        return y / static_cast<double>(p.getStateCount() - 2) > 3;
    };
    unsigned int moreThanTwo = 0;
    for (const char *seed : {"1", "2", "3", "4", "5", "6", "7", "8", "9", "10"})
    {
        SCOPED_TRACE(std::string("seed ") + seed);
        og::SimpleSetup ss(space);
        ss.setStateValidityChecker([&ss](const ob::State *s) {
            const auto *se2 = s->as<ob::SE2StateSpace::StateType>();
            const bool inBlock = se2->getX() >= 3 && se2->getX() <= 7 && se2->getY() >= 2 && se2->getY() <= 4;
            return ss.getSpaceInformation()->satisfiesBounds(s) && !inBlock;
        });
        ss.getSpaceInformation()->setStateValidityCheckingResolution(0.002);
        ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
        start->setXY(0.5, 3);
        start->setYaw(0);
        goal->setXY(9.5, 3);
        goal->setYaw(1.0);
        ss.setStartAndGoalStates(start, goal);
        auto planner = std::make_shared<CTopPRM>(ss.getSpaceInformation());
        planner->params().setParam("seed", seed);
        planner->params().setParam("samples", "300");
        ss.setPlanner(planner);
        ASSERT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        const auto paths = solutions(ss);
        ASSERT_GE(paths.size(), 2u);
        for (const auto &p : paths)
            EXPECT_TRUE(p.check());
        EXPECT_TRUE(std::any_of(paths.begin(), paths.end(), above));
        EXPECT_TRUE(std::any_of(paths.begin(), paths.end(), [&](const og::PathGeometric &p) { return !above(p); }));
        if (paths.size() > 2)
            ++moreThanTwo;
    }
    // UVD keeps apart some paths of one class: one that hugs the block's
    // face has no visible matching to a straighter one (3 of seeds 1..30).
    EXPECT_LE(moreThanTwo, 1u);
}

namespace
{
    //  A wall across x = 5 (thickness 1) with two windows, y in [1, 3] and
    //  y in [7, 9], every other coordinate free; start and goal on either
    //  side at y = 5: two classes of equal length. Returns, per seed, the
    //  windows the returned paths pass ("A", "B").
    std::set<std::string> windowsPassed(const og::SimpleSetup &ss, int xIndex, int yIndex)
    {
        std::set<std::string> passed;
        for (const auto &p : solutions(ss))
            for (std::size_t i = 0; i + 1 < p.getStateCount(); ++i)
            {
                std::vector<double> a, b;
                ss.getStateSpace()->copyToReals(a, p.getState(static_cast<unsigned int>(i)));
                ss.getStateSpace()->copyToReals(b, p.getState(static_cast<unsigned int>(i + 1)));
                if ((a[xIndex] - 5) * (b[xIndex] - 5) <= 0 && a[xIndex] != b[xIndex])
                {
                    const double t = (5 - a[xIndex]) / (b[xIndex] - a[xIndex]);
                    passed.insert(a[yIndex] + t * (b[yIndex] - a[yIndex]) < 5 ? "A" : "B");
                }
            }
        return passed;
    }

    bool inWall(double x, double y, double radius)
    {
        const bool inSlab = x > 4.5 - radius && x < 5.5 + radius;
        const bool inWindow = (y > 1 + radius && y < 3 - radius) || (y > 7 + radius && y < 9 - radius);
        return inSlab && !inWindow;
    }

    /// Runs CTopPRM with seeds 1..20 and counts the runs that return both windows.
    int runsWithBothWindows(const std::function<og::SimpleSetupPtr()> &make, int xIndex, int yIndex)
    {
        int both = 0;
        for (unsigned int seed = 1; seed <= 20; ++seed)
        {
            auto ss = make();
            auto planner = std::make_shared<CTopPRM>(ss->getSpaceInformation());
            planner->params().setParam("seed", std::to_string(seed));
            planner->params().setParam("samples", "300");
            ss->setPlanner(planner);
            EXPECT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
            for (const auto &p : solutions(*ss))
                EXPECT_TRUE(p.check());
            both += windowsPassed(*ss, xIndex, yIndex).size() == 2;
        }
        return both;
    }
} // namespace

TEST(CTopPRM, FindsBothWindowsOfAWallInR4)
{
    auto make = [] {
        auto space = std::make_shared<ob::RealVectorStateSpace>(4);
        space->setBounds(0, 10);
        auto ss = std::make_shared<og::SimpleSetup>(space);
        const ob::SpaceInformation *si = ss->getSpaceInformation().get();
        ss->setStateValidityChecker([si](const ob::State *s) {
            const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
            return si->satisfiesBounds(s) && !inWall(v->values[0], v->values[1], 0.2);
        });
        ss->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
        ob::ScopedState<> start(space), goal(space);
        start = std::vector<double>{1, 5, 5, 5};
        goal = std::vector<double>{9, 5, 5, 5};
        ss->setStartAndGoalStates(start, goal);
        return ss;
    };
    EXPECT_GE(runsWithBothWindows(make, 0, 1), 19);
}

TEST(CTopPRM, FindsBothWindowsOfAWallInSE3)
{
    auto make = [] {
        auto space = std::make_shared<ob::SE3StateSpace>();
        ob::RealVectorBounds bounds(3);
        bounds.setLow(0);
        bounds.setHigh(10);
        space->setBounds(bounds);
        auto ss = std::make_shared<og::SimpleSetup>(space);
        const ob::SpaceInformation *si = ss->getSpaceInformation().get();
        // A sphere-sized rigid body: its orientation never collides.
        ss->setStateValidityChecker([si](const ob::State *s) {
            const auto *v = s->as<ob::SE3StateSpace::StateType>();
            return si->satisfiesBounds(s) && !inWall(v->getX(), v->getY(), 0.2);
        });
        ss->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
        ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
        start->setXYZ(1, 5, 5);
        start->rotation().setIdentity();
        goal->setXYZ(9, 5, 5);
        goal->rotation().setIdentity();
        ss->setStartAndGoalStates(start, goal);
        return ss;
    };
    EXPECT_GE(runsWithBothWindows(make, 0, 1), 19);
}
