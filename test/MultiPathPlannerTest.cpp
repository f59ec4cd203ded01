#include <ctopprm/CTopPRM.h>
#include <ctopprm/MultiPathPlanner.h>
#include <ctopprm/PlannerRegistry.h>

#include "TestWorlds.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>
#include <ompl/util/Time.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <tuple>

using namespace ctopprm;
namespace ob = ompl::base;

namespace
{
    const std::vector<std::string> multiPathPlanners{"CTopPRM", "RAPTOR", "BlockingSpheres", "P-D-PRM"};

    ob::PlannerPtr planner(const std::string &name)
    {
        return makePlanner(name, test::planarWorld(10, 6, {{3, 2, 7, 4}}, 0.02));
    }
} // namespace

TEST(MultiPathPlanner, EveryPlannerDeclaresTheSharedSettingsAlike)
{
    const auto reference = planner("CTopPRM");
    for (const auto &name : multiPathPlanners)
    {
        const auto p = planner(name);
        EXPECT_EQ(p->getName(), name);
        for (const auto *setting :
             {"samples", "ellipse_ratio", "kappa_s", "uvd_resolution", "sampling_attempts", "seed"})
        {
            ASSERT_TRUE(p->params().hasParam(setting)) << name << " " << setting;
            EXPECT_EQ(p->params()[setting].getValue(), reference->params()[setting].getValue()) << name;
            EXPECT_EQ(p->params()[setting].getRangeSuggestion(), reference->params()[setting].getRangeSuggestion());
        }
    }
}

TEST(MultiPathPlanner, ParametersAreReadByTheStrictParser)
{
    // OMPL's own parameters read "5e2" as 5, "7.9" as 7 and "-1" as 2^32 - 1.
    for (const auto &name : multiPathPlanners)
    {
        auto p = planner(name);
        auto &params = p->params();
        EXPECT_TRUE(params.setParam("samples", "5e2"));
        EXPECT_EQ(params["samples"].getValue(), "500");
        for (const auto *bad : {"500abc", "7.9", "-1", "1e10", "", "nan", "inf"})
        {
            EXPECT_FALSE(params.setParam("samples", bad)) << name << " '" << bad << "'";
            EXPECT_EQ(params["samples"].getValue(), "500");
        }
        EXPECT_FALSE(params.setParam("kappa_s", "0.5"));
        EXPECT_TRUE(params.setParam("kappa_s", "1.23456789012345"));
        EXPECT_EQ(params["kappa_s"].getValue(), "1.23456789012345");
    }
}

TEST(MultiPathPlanner, SetSettingNamesTheSettingAndTheProblem)
{
    auto p = planner("BlockingSpheres");
    auto &multi = dynamic_cast<MultiPathPlanner &>(*p);
    try
    {
        multi.setSetting("max_paths", "12.5");
        ADD_FAILURE() << "12.5 paths accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), "setting max_paths: '12.5' is not a whole number");
    }
    try
    {
        multi.setSetting("samples", "1e10");
        ADD_FAILURE() << "1e10 samples accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), "setting samples: 1e+10 is outside [3, 1e+07]");
    }
    EXPECT_TRUE(multi.hasSetting("splice"));
    EXPECT_FALSE(multi.hasSetting("kappa_p"));
}

TEST(MultiPathPlanner, ApplySettingsSkipsOrRefusesAnotherPlannersSetting)
{
    auto p = planner("RAPTOR");
    const NamedSettings named{{"kappa_p", "2.5"}, {"samples", "321"}};
    EXPECT_THROW(applySettings(*p, named, OtherSettings::refuse), std::invalid_argument);
    applySettings(*p, named, OtherSettings::skip);
    EXPECT_EQ(p->params()["samples"].getValue(), "321");
    EXPECT_THROW(applySettings(*p, {{"samples", "many"}}, OtherSettings::skip), std::invalid_argument);
    // An OMPL planner gets its own parameters by name.
    auto prm = planner("PRM");
    applySettings(*prm, {{"max_nearest_neighbors", "7"}, {"kappa_s", "2"}}, OtherSettings::skip);
    EXPECT_EQ(prm->params()["max_nearest_neighbors"].getValue(), "7");
}

TEST(MultiPathPlanner, CheckSettingsKnowsEveryPlannersSettings)
{
    EXPECT_NO_THROW(checkSettings({{"kappa_p", "2"}, {"splice", "0"}, {"max_raw_paths", "10"}}));
    EXPECT_THROW(checkSetting("warp", "9"), std::invalid_argument);
    EXPECT_THROW(checkSetting("splice", "3"), std::invalid_argument);
    EXPECT_THROW(checkSettings({{"max_clusters", "4"}, {"min_clusters", "5"}}), std::invalid_argument);
}

TEST(MultiPathPlanner, SolveChecksSettingsSetAfterSetup)
{
    auto ss = test::blockProblem();
    auto p = std::make_shared<CTopPRM>(ss->getSpaceInformation());
    ss->setPlanner(p);
    ss->setup();
    ASSERT_TRUE(p->params().setParam("min_clusters", "12"));
    EXPECT_THROW(ss->solve(1.0), ompl::Exception);
}

TEST(MultiPathPlanner, RefusesAUvdResolutionThatWouldNotFitInMemory)
{
    // The block world's extent is about 11.7: 1e-7 would sample a path 10^8 times.
    for (const auto &name : multiPathPlanners)
    {
        auto ss = test::blockProblem();
        auto p = makePlanner(name, ss->getSpaceInformation());
        ASSERT_TRUE(p->params().setParam("uvd_resolution", "1e-7"));
        ss->setPlanner(p);
        const auto began = ompl::time::now();
        EXPECT_THROW(ss->solve(10.0), ompl::Exception) << name;
        EXPECT_LT(ompl::time::seconds(ompl::time::now() - began), 1.0) << name;
    }
}

namespace
{
    /// A motion check that asks the world directly (every 0.01 m), not
    /// through the space information's validity checker, so that the
    /// checker's calls are only those the planner makes itself.
    class DirectMotionValidator : public ob::MotionValidator
    {
    public:
        DirectMotionValidator(const ob::SpaceInformationPtr &si, std::function<bool(const ob::State *)> free)
            : ob::MotionValidator(si), free_(std::move(free))
        {}
        bool checkMotion(const ob::State *a, const ob::State *b) const override
        {
            ob::State *between = si_->allocState();
            const auto steps = static_cast<int>(std::ceil(si_->distance(a, b) / 0.01));
            bool ok = true;
            for (int i = 0; i <= steps && ok; ++i)
            {
                si_->getStateSpace()->interpolate(a, b, steps == 0 ? 0.0 : static_cast<double>(i) / steps, between);
                ok = free_(between);
            }
            si_->freeState(between);
            ok ? ++valid_ : ++invalid_;
            return ok;
        }
        bool checkMotion(const ob::State *, const ob::State *, std::pair<ob::State *, double> &) const override
        {
            throw ompl::Exception("DirectMotionValidator", "lastValid is not used by the planners");
        }

    private:
        std::function<bool(const ob::State *)> free_;
    };
} // namespace

TEST(MultiPathPlanner, StageCheckCountsAddUpToTheChecksTheSpaceWasAsked)
{
    for (const auto &name : multiPathPlanners)
    {
        SCOPED_TRACE(name);
        auto ss = test::blockProblem();
        const auto si = ss->getSpaceInformation();
        const auto world = si->getStateValidityChecker();
        std::size_t stateChecks = 0;
        si->setStateValidityChecker([&stateChecks, world](const ob::State *s) {
            ++stateChecks;
            return world->isValid(s);
        });
        si->setMotionValidator(
            std::make_shared<DirectMotionValidator>(si, [world](const ob::State *s) { return world->isValid(s); }));
        si->setup();
        auto p = makePlanner(name, si);
        applySettings(*p, {{"seed", "2"}, {"samples", "300"}, {"uvd_resolution", "0.05"}}, OtherSettings::refuse);
        ss->setPlanner(p);
        ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        const auto &statistics = dynamic_cast<const MultiPathPlanner &>(*p).statistics();
        double states = 0, motions = 0;
        for (const auto &stage : {roadmapStage, clusteringStage, pathSearchStage, filteringStage})
        {
            states += statistics[stage.stateChecks];
            motions += statistics[stage.motionChecks];
        }
        const auto &validator = *si->getMotionValidator();
        EXPECT_EQ(motions, static_cast<double>(validator.getValidMotionCount() + validator.getInvalidMotionCount()));
        // Reading the query checks the start and the goal, outside every stage.
        EXPECT_EQ(states + 2, static_cast<double>(stateChecks));
        EXPECT_GT(statistics[Statistic::roadmapMotionChecks], 0.0);
        EXPECT_GT(statistics[Statistic::filteringMotionChecks], 0.0);
    }
}

TEST(MultiPathPlanner, EveryPlannerFillsEveryStatisticItRegisters)
{
    for (const auto &name : multiPathPlanners)
    {
        SCOPED_TRACE(name);
        auto ss = test::blockProblem();
        auto p = makePlanner(name, ss->getSpaceInformation());
        applySettings(*p, {{"seed", "2"}, {"samples", "300"}, {"uvd_resolution", "0.05"}}, OtherSettings::refuse);
        ss->setPlanner(p);
        ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        const auto &registered = p->getPlannerProgressProperties();
        for (const auto &info : statisticTable)
        {
            const bool has = registered.count(info.property) == 1;
            EXPECT_EQ(has, !info.clusteringOnly || name == "CTopPRM") << info.property;
            // A stage may need no checks at all (CTopPRM's search runs on the cluster graph).
            const bool checkCount = std::string(info.property).find("checks INTEGER") != std::string::npos &&
                                    info.id != Statistic::uvdChecks;
            if (has && !checkCount)
                EXPECT_GT(std::stod(registered.at(info.property)()), 0.0) << info.property;
            if (has && checkCount)
                EXPECT_GE(std::stod(registered.at(info.property)()), 0.0) << info.property;
        }
        const auto &statistics = dynamic_cast<const MultiPathPlanner &>(*p).statistics();
        EXPECT_EQ(statistics[Statistic::distinctPaths],
                  static_cast<double>(ss->getProblemDefinition()->getSolutionCount()));
    }
}

namespace
{
    /// Fires from its \p fireAt-th question on; counts the questions.
    struct CountingTermination
    {
        explicit CountingTermination(std::size_t fireAt) : fireAt_(fireAt) {}
        ob::PlannerTerminationCondition condition()
        {
            return ob::PlannerTerminationCondition([this] { return ++asked_ >= fireAt_; });
        }
        std::size_t asked() const { return asked_; }

    private:
        std::size_t fireAt_;
        std::size_t asked_{0};
    };
} // namespace

// Every stage has its own way out when the time is up; a condition that
// fires at its k-th question, for k spread over a whole solve, takes each
// of them without depending on the machine's speed.
TEST(MultiPathPlanner, EveryPlannerStopsCleanlyWhereverTheTerminationConditionFires)
{
    const std::vector<std::pair<std::string, NamedSettings>> runs{{"CTopPRM", {}},
                                                                  {"CTopPRM", {{"anytime", "1"}, {"max_rounds", "3"}}},
                                                                  {"RAPTOR", {}},
                                                                  {"BlockingSpheres", {}},
                                                                  {"P-D-PRM", {}}};
    for (const auto &[name, extra] : runs)
    {
        SCOPED_TRACE(name + (extra.empty() ? "" : " anytime"));
        auto solveUntil = [&, &name = name, &extra = extra](std::size_t fireAt) {
            auto ss = test::blockProblem();
            auto p = makePlanner(name, ss->getSpaceInformation());
            applySettings(*p, {{"seed", "4"}, {"samples", "200"}, {"uvd_resolution", "0.05"}}, OtherSettings::refuse);
            applySettings(*p, extra, OtherSettings::refuse);
            ss->setPlanner(p);
            CountingTermination termination(fireAt);
            const auto status = ss->solve(termination.condition());
            return std::make_tuple(ss, status, termination.asked());
        };
        const auto [whole, wholeStatus, questions] = solveUntil(std::numeric_limits<std::size_t>::max());
        ASSERT_EQ(wholeStatus, ob::PlannerStatus::EXACT_SOLUTION);
        ASSERT_GT(questions, 100u);
        for (std::size_t fireAt = 1; fireAt < questions; fireAt = fireAt * 5 / 4 + 1)
        {
            SCOPED_TRACE("fires at question " + std::to_string(fireAt) + " of " + std::to_string(questions));
            const auto [ss, status, asked] = solveUntil(fireAt);
            ASSERT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::TIMEOUT);
            const auto &pdef = *ss->getProblemDefinition();
            EXPECT_EQ(status == ob::PlannerStatus::EXACT_SOLUTION, pdef.getSolutionCount() > 0);
            const auto si = ss->getSpaceInformation();
            for (const auto &solution : pdef.getSolutions())
            {
                const auto &path = *solution.path_->as<ompl::geometric::PathGeometric>();
                EXPECT_TRUE(path.check());
                EXPECT_TRUE(si->equalStates(path.getState(0), pdef.getStartState(0)));
                EXPECT_TRUE(
                    pdef.getGoal()->isSatisfied(path.getState(static_cast<unsigned int>(path.getStateCount() - 1))));
            }
        }
    }
}
