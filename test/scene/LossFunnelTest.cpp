#include <ctopprm/scene/LossFunnel.h>

#include <ctopprm/scene/GateLabeller.h>

#include <ctopprm/CTopPRM.h>
#include <ctopprm/PlannerRegistry.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <gtest/gtest.h>

using namespace ctopprm;
using namespace ctopprm::scene;

namespace
{
    //  y
    //  10 +------------------------------+
    //     |               G              |   a wall at y = 5 with three windows:
    //   5 |=W3=======W1============W2====|   W1 on the straight way, W2 a detour,
    //     |               S              |   W3 narrower than the robot
    //   0 +------------------------------+ x
    //     0   1 1.3     4 5       8 9   10
    const std::string threeWindows = R"(name: three-windows
space: planar
plane_height: 1
bounds: {min: [0, 0, 0], max: [10, 10, 2]}
robot_radius: 0.2
resolution: 0.05
classes: ["W1", "W2", "W3"]
settings: {samples: 400, kappa_p: 3, kappa_s: 1.0, seed: 1}
obstacles:
  - type: wall
    axis: y
    thickness: [4.8, 5.2]
    x: [0, 10]
    z: [0, 2]
    holes:
      - {gate: W1, x: [4, 5], z: [0, 2]}
      - {gate: W2, x: [8, 9], z: [0, 2]}
      - {gate: W3, x: [1, 1.3], z: [0, 2]}
queries:
  - {name: across, start: [4.5, 1], goal: [4.5, 9]}
)";

    /// Adds the given vertices (x, y), start first and goal second, and undirected edges to \p data.
    void planarRoadmap(ompl::base::PlannerData &data, const std::vector<std::pair<double, double>> &points,
                       const std::vector<std::pair<unsigned int, unsigned int>> &edges)
    {
        const auto &si = data.getSpaceInformation();
        std::vector<ompl::base::State *> states;
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            states.push_back(si->allocState());
            auto *s = states.back()->as<ompl::base::RealVectorStateSpace::StateType>();
            s->values[0] = points[i].first;
            s->values[1] = points[i].second;
            const ompl::base::PlannerDataVertex v(states.back());
            if (i == 0)
                data.addStartVertex(v);
            else if (i == 1)
                data.addGoalVertex(v);
            else
                data.addVertex(v);
        }
        // PlannerData keeps pointers to the states: make it own copies.
        data.decoupleFromPlanner();
        for (auto *s : states)
            si->freeState(s);
        for (const auto &[u, v] : edges)
        {
            data.addEdge(u, v);
            data.addEdge(v, u);
        }
    }
} // namespace

TEST(LossFunnel, RoadmapHasLabelFollowsTheGatesOfItsEdges)
{
    //  S (0, 0) - A (5, 2) - G (10, 0), and B (5, -2) joined to S only.
    const std::vector<Gate> gates{{"up", {{4, 1, -1}, {6, 3, 1}}}, {"down", {{4, -3, -1}, {6, -1, 1}}}};
    const RobotPosition position{2, 0.0};
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    space->setBounds(-100, 100);
    ompl::base::PlannerData data(std::make_shared<ompl::base::SpaceInformation>(space));
    planarRoadmap(data, {{0, 0}, {10, 0}, {5, 2}, {5, -2}}, {{0, 2}, {2, 1}, {0, 3}});
    EXPECT_TRUE(roadmapHasLabel(data, position, gates, {"up"}));
    EXPECT_FALSE(roadmapHasLabel(data, position, gates, {"down"}));
    EXPECT_FALSE(roadmapHasLabel(data, position, gates, {}));
    // S-B-S-A-G passes down, then up: a walk may turn back.
    EXPECT_TRUE(roadmapHasLabel(data, position, gates, {"down", "up"}));
    // Lingering in a gate across a joint counts once, as gateLabel() says.
    EXPECT_FALSE(roadmapHasLabel(data, position, gates, {"up", "up"}));
}

TEST(LossFunnel, NamesTheStageThatLostEachClass)
{
    const auto scene = parseScene(threeWindows, "three-windows.yaml", ".");
    const auto &query = scene.defaultQuery();
    auto ss = makeSimpleSetup(scene, query);
    auto planner = std::make_shared<CTopPRM>(ss->getSpaceInformation());
    applySettings(*planner, query.settings, OtherSettings::refuse);
    LossFunnel funnel(scene);
    planner->setPathsObserver(funnel.observer());
    ss->setPlanner(planner);
    ASSERT_EQ(ss->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ompl::base::PlannerData data(ss->getSpaceInformation());
    planner->getPlannerData(data);
    // W1 is the shortest; kappa_s 1.0 prunes every longer class; no free edge fits through W3.
    EXPECT_EQ(funnel.losses(data), (std::vector<Loss>{Loss::none, Loss::prune, Loss::roadmap}));
}

TEST(LossFunnel, AClassThatReturnsAfterShorteningWasNotLost)
{
    const auto scene = parseScene(threeWindows, "three-windows.yaml", ".");
    auto ss = makeSimpleSetup(scene, scene.defaultQuery());
    const auto &si = ss->getSpaceInformation();
    // S (4.5, 1) - G (4.5, 9) joined through W1 and through W2.
    ompl::base::PlannerData data(si);
    planarRoadmap(data, {{4.5, 1}, {4.5, 9}, {4.5, 5}, {8.5, 5}}, {{0, 2}, {2, 1}, {0, 3}, {3, 1}});
    auto path = [&](const std::vector<std::pair<double, double>> &points) {
        ompl::geometric::PathGeometric p(si);
        ompl::base::ScopedState<> s(si);
        for (const auto &[x, y] : points)
        {
            s[0] = x;
            s[1] = y;
            p.append(s.get());
        }
        return p;
    };
    const auto w1 = path({{4.5, 1}, {4.5, 9}});
    // Through W2, back down through W1 and up through W2 again: labelled W2 W1 W2.
    const auto looping = path({{4.5, 1}, {8.5, 4}, {8.5, 6}, {4.5, 6}, {4.5, 4}, {8.5, 4}, {8.5, 9}, {4.5, 9}});
    const auto w2 = path({{4.5, 1}, {8.5, 5}, {4.5, 9}});
    ASSERT_EQ(labelText(gateLabel(looping, scene.robotPosition(), scene.gates)), "W2 W1 W2");
    ASSERT_EQ(labelText(gateLabel(w2, scene.robotPosition(), scene.gates)), "W2");
    LossFunnel funnel(scene);
    auto observe = funnel.observer();
    observe(PathStage::raw, 0, {w1, looping});
    observe(PathStage::shortened, 0, {w1, w2});
    observe(PathStage::pruned, 0, {w1, w2});
    observe(PathStage::distinct, 0, {w1});
    // W2 was missing from the raw paths and lost for good by the UVD filter.
    EXPECT_EQ(funnel.losses(data), (std::vector<Loss>{Loss::none, Loss::uvdFilter, Loss::roadmap}));
    observe = funnel.observer();
    observe(PathStage::raw, 0, {w1, looping});
    observe(PathStage::shortened, 0, {w1, w2});
    observe(PathStage::pruned, 0, {w1, w2});
    observe(PathStage::distinct, 0, {w1, w2});
    EXPECT_EQ(funnel.losses(data), (std::vector<Loss>{Loss::none, Loss::none, Loss::roadmap}));
}
