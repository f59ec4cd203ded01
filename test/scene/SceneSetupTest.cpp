#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>
#include <ctopprm/scene/SceneValidityChecker.h>
#include <ctopprm/scene/SweptSphereMotionValidator.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace ctopprm::scene;
namespace ob = ompl::base;

namespace
{
    // A planar robot (radius 0.5) at z = 2 above a floor slab whose top is
    // 1.5 (touching the robot's sphere from below), under a ceiling at 4
    // (out of its reach), with one post through its plane at x = 5, a wall
    // beyond the bounds that the sphere touches at x = 10 and one beyond
    // its reach.
    const char *planarScene = R"(
name: slab
space: planar
plane_height: 2.0
bounds: {min: [0, 0, 0], max: [10, 10, 5]}
robot_radius: 0.5
resolution: 0.1
obstacles:
  - {type: box, min: [0, 0, 1.0], max: [3, 10, 1.5]}
  - {type: box, min: [0, 0, 4.0], max: [10, 10, 4.5]}
  - {type: cylinder, center: [5, 5], radius: 1, z: [0, 5]}
  - {type: box, min: [10.5, 0, 0], max: [11, 10, 5]}
  - {type: box, min: [12, 0, 0], max: [13, 10, 5]}
queries:
  - {name: default, start: [8, 1], goal: [8, 9]}
)";

    void set(ob::State *s, double x, double y)
    {
        s->as<ob::RealVectorStateSpace::StateType>()->values[0] = x;
        s->as<ob::RealVectorStateSpace::StateType>()->values[1] = y;
    }
} // namespace

TEST(SceneSetup, ChecksInReachGiveTheVerdictsOfTheWholeWorld)
{
    const auto scene = parseScene(planarScene, "slab.yaml", ".");
    const auto space = makeSceneSpace(scene, MotionCheck::SweptSphere);
    // The same checks over every obstacle, as a reference.
    auto whole = std::make_shared<ob::SpaceInformation>(space.si->getStateSpace());
    whole->setStateValidityChecker(
        std::make_shared<SceneValidityChecker>(whole, space.world, scene.robotRadius, space.position));
    whole->setMotionValidator(
        std::make_shared<SweptSphereMotionValidator>(whole, space.world, scene.robotRadius, space.position));
    whole->setup();

    ompl::RNG rng(7);
    ob::State *a = space.si->allocState();
    ob::State *b = space.si->allocState();
    int invalid = 0;
    int blocked = 0;
    for (int i = 0; i < 20000; ++i)
    {
        set(a, rng.uniformReal(0, 10), rng.uniformReal(0, 10));
        set(b, rng.uniformReal(0, 10), rng.uniformReal(0, 10));
        ASSERT_EQ(space.si->isValid(a), whole->isValid(a)) << i;
        ASSERT_EQ(space.si->checkMotion(a, b), whole->checkMotion(a, b)) << i;
        invalid += whole->isValid(a) ? 0 : 1;
        blocked += whole->checkMotion(a, b) ? 0 : 1;
    }
    // Both kinds of answer were asked: the floor and the post block.
    EXPECT_GT(invalid, 1000);
    EXPECT_GT(blocked, 5000);
    space.si->freeState(a);
    space.si->freeState(b);
}

TEST(SceneSetup, RobotTouchingAnObstacleAtTheEdgeOfItsReachCollides)
{
    const auto scene = parseScene(planarScene, "slab.yaml", ".");
    const auto space = makeSceneSpace(scene, MotionCheck::SweptSphere);
    ob::State *s = space.si->allocState();
    set(s, 1, 5); // over the floor, whose top the sphere touches
    EXPECT_FALSE(space.si->isValid(s));
    set(s, 8, 5); // beside it: free
    EXPECT_TRUE(space.si->isValid(s));
    set(s, 10, 5); // at the bounds, touching the wall beyond them
    EXPECT_FALSE(space.si->isValid(s));
    set(s, 9.9, 5);
    EXPECT_TRUE(space.si->isValid(s));
    space.si->freeState(s);
}

TEST(SceneSetup, ClearanceMeasuresObstaclesOutOfReach)
{
    const auto scene = parseScene(planarScene, "slab.yaml", ".");
    const auto space = makeSceneSpace(scene, MotionCheck::SweptSphere);
    ob::State *s = space.si->allocState();
    // At (8, 1) the post is 3.6 away and the ceiling 2 above: the ceiling,
    // which no check asks, is the nearest.
    set(s, 8, 1);
    EXPECT_NEAR(space.si->getStateValidityChecker()->clearance(s), 2.0 - scene.robotRadius, 1e-9);
    space.si->freeState(s);
}
