#include <ctopprm/CTopPRM.h>
#include <ctopprm/MultiPathPlanner.h>
#include <ctopprm/PlannerRegistry.h>

#include "TestWorlds.h"

#include <ompl/util/Exception.h>
#include <ompl/util/Time.h>

#include <gtest/gtest.h>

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
            if (has)
                EXPECT_GT(std::stod(registered.at(info.property)()), 0.0) << info.property;
        }
        const auto &statistics = dynamic_cast<const MultiPathPlanner &>(*p).statistics();
        EXPECT_EQ(statistics[Statistic::distinctPaths],
                  static_cast<double>(ss->getProblemDefinition()->getSolutionCount()));
    }
}
