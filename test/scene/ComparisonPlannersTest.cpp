// The paper's comparison methods on its scenes: the properties every
// multi-path planner of the library owes its users, and the behaviour that
// identifies each method.

#include <ctopprm/PlannerRegistry.h>
#include <ctopprm/comparison/BlockingSpheresPRM.h>
#include <ctopprm/comparison/PathDeformationPRM.h>
#include <ctopprm/comparison/RaptorTopoPRM.h>
#include <ctopprm/scene/GateLabeller.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include "comparison/BlockingSpheres.h"
#include "pipeline/Deformation.h"
#include "pipeline/SeededSampler.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>

#include <gtest/gtest.h>

using namespace ctopprm;
namespace og = ompl::geometric;

namespace
{
    std::string scenePath(const std::string &name)
    {
        return std::string(CTOPPRM_SCENES_DIR) + "/" + name + ".yaml";
    }

    const auto never = ompl::base::plannerNonTerminatingCondition();
} // namespace

TEST(ComparisonPlanners, ReturnValidDistinctSortedPathsWithinKappaS)
{
    for (const char *planner : {"RAPTOR", "BlockingSpheres", "P-D-PRM"})
    {
        // UVD keeps apart some paths of one homotopy class (a path that hugs
        // an obstacle's face has no visible matching to a straighter one):
        // of seeds 1..40 on these maps, one run of all three planners'
        // returned two paths through the same gates (P-D-PRM, windows-1-3-1,
        // seed 2). At most one such run a planner, then.
        unsigned int repeatedGates = 0;
        for (const char *name : {"windows-1-3-1", "windows-0-3-0", "poles", "building"})
        {
            const auto scene = scene::loadScene(scenePath(name));
            const auto &query = scene.defaultQuery();
            // The building is the slowest: one seed of it.
            for (unsigned int seed = 1; seed <= (std::string(name) == "building" ? 1u : 10u); ++seed)
            {
                SCOPED_TRACE(std::string(planner) + " " + name + " seed " + std::to_string(seed));
                auto ss = scene::makeSimpleSetup(scene, query);
                auto p = makePlanner(planner, ss->getSpaceInformation());
                applySettings(*p, query.settings, OtherSettings::skip);
                applySettings(*p, {{"seed", std::to_string(seed)}}, OtherSettings::refuse);
                const double kappaS = std::stod(p->params()["kappa_s"].getValue());
                ss->setPlanner(p);
                ASSERT_EQ(ss->solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
                const scene::RobotPosition position = scene.robotPosition();
                std::vector<og::PathGeometric> paths;
                for (const auto &s : ss->getProblemDefinition()->getSolutions())
                    paths.push_back(*s.path_->as<og::PathGeometric>());
                std::set<std::string> labels;
                for (std::size_t i = 0; i < paths.size(); ++i)
                {
                    const auto &path = paths[i];
                    EXPECT_TRUE(path.check());
                    EXPECT_TRUE(position(path.getState(0)).isApprox(query.start));
                    EXPECT_TRUE(position(path.getState(static_cast<unsigned int>(path.getStateCount() - 1)))
                                    .isApprox(query.goal));
                    EXPECT_LE(path.length(), kappaS * paths.front().length() + 1e-9);
                    if (i > 0)
                        EXPECT_LE(paths[i - 1].length(), path.length());
                    for (std::size_t j = 0; j < i; ++j)
                        EXPECT_EQ(uvdDeformable(path, paths[j], scene.resolution, never), false);
                    labels.insert(scene::labelText(scene::gateLabel(path, position, scene.gates)));
                }
                if (labels.size() != paths.size() && !scene.gates.empty())
                    ++repeatedGates;
            }
        }
        EXPECT_LE(repeatedGates, 1u) << planner;
    }
}

TEST(ComparisonPlanners, RaptorRoadmapIsGuardConnectorBipartiteWithGuardsHiddenFromEachOther)
{
    const auto scene = scene::loadScene(scenePath("poles"));
    auto ss = scene::makeSimpleSetup(scene, scene.defaultQuery());
    auto planner = std::make_shared<RaptorTopoPRM>(ss->getSpaceInformation());
    planner->params().setParam("seed", "3");
    ss->setPlanner(planner);
    ASSERT_TRUE(ss->solve(30.0));
    ompl::base::PlannerData data(ss->getSpaceInformation());
    planner->getPlannerData(data);
    const auto &si = *ss->getSpaceInformation();
    std::vector<unsigned int> guards;
    for (unsigned int v = 0; v < data.numVertices(); ++v)
    {
        if (data.getVertex(v).getTag() == 1)
            guards.push_back(v);
        std::vector<unsigned int> out;
        data.getEdges(v, out);
        for (unsigned int n : out)
            EXPECT_NE(data.getVertex(v).getTag(), data.getVertex(n).getTag()) << "edge " << v << "-" << n;
        if (data.getVertex(v).getTag() == 0)
            EXPECT_EQ(out.size(), 2u) << "connector " << v;
    }
    ASSERT_GE(guards.size(), 3u);
    for (std::size_t i = 0; i < guards.size(); ++i)
        for (std::size_t j = i + 1; j < guards.size(); ++j)
            EXPECT_FALSE(si.checkMotion(data.getVertex(guards[i]).getState(), data.getVertex(guards[j]).getState()));
}

TEST(ComparisonPlanners, BlockingTheFirstPathsNarrowestPointOpensTheOtherWindow)
{
    // windows 0-2-0: the shortest way is through B1; a blocking sphere at its
    // narrowest point (in the window) leaves B2 for the next Dijkstra.
    const auto scene = scene::loadScene(scenePath("windows-0-2-0"));
    auto ss = scene::makeSimpleSetup(scene, scene.defaultQuery());
    const auto si = ss->getSpaceInformation();
    const auto &pdef = *ss->getProblemDefinition();
    const auto *start = pdef.getStartState(0);
    const auto *goal = pdef.getGoal()->as<ompl::base::GoalState>()->getState();
    Roadmap roadmap(si, start, goal);
    SeededSampler sampler(si, 5);
    ASSERT_TRUE(sampler.setInformed(start, goal, 3.0 * si->distance(start, goal)));
    RoadmapSettings settings;
    settings.samples = 1000;
    settings.neighbours = 13;
    settings.samplingAttempts = 100;
    ASSERT_TRUE(buildConnectedRoadmap(roadmap, sampler, settings, never));
    EXPECT_EQ(roadmap.vertexCount(), 1000u);
    std::vector<bool> blocked(roadmap.vertexCount(), false);
    const auto checker = si->getStateValidityChecker();
    const auto found = findBlockedPaths(
        roadmap, [&](const ompl::base::State *s) { return checker->clearance(s); }, 30, blocked, never);
    ASSERT_GE(found.size(), 2u);
    const scene::RobotPosition position = scene.robotPosition();
    auto label = [&](const RoadmapPath &p) {
        return scene::labelText(scene::gateLabel(toPath(roadmap, p), position, scene.gates));
    };
    EXPECT_EQ(label(found[0].path), "B1");
    const auto &b1 = scene.gates[0].region;
    ASSERT_TRUE(found[0].centre);
    const auto centre = position(roadmap.state(*found[0].centre));
    EXPECT_NEAR(centre.x(), b1.center().x(), 2.5);
    EXPECT_NEAR(centre.y(), b1.center().y(), 2.5);
    bool otherWindow = false;
    for (const auto &f : found)
        otherWindow = otherWindow || label(f.path) == "B2";
    EXPECT_TRUE(otherWindow);
    for (const auto &p : splicePaths(roadmap, found, blocked, never))
    {
        EXPECT_TRUE(toPath(roadmap, p).check());
        EXPECT_EQ(p.vertices.front(), roadmap.start());
        EXPECT_EQ(p.vertices.back(), roadmap.goal());
    }
}
