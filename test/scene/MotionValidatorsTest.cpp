#include <ctopprm/scene/ResolutionMotionValidator.h>
#include <ctopprm/scene/SceneValidityChecker.h>
#include <ctopprm/scene/SweptSphereMotionValidator.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <gtest/gtest.h>

using namespace ctopprm::scene;
namespace ob = ompl::base;

namespace
{
    //  y
    //  2 +---------|---------+      a wall 0.02 thick at x = 5, planar at z = 1,
    //    S  ...... | ......  G      robot radius 0.05: a discrete check every
    //  0 +---------|---------+      0.2 m steps over it; the capsule does not.
    //    0         5        10
    struct World
    {
        ob::SpaceInformationPtr si;
        std::shared_ptr<CollisionWorld> world;
        RobotPosition position{2, 1.0};
        ob::State *a;
        ob::State *b;

        World()
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            space->setBounds(0, 10);
            si = std::make_shared<ob::SpaceInformation>(space);
            world = std::make_shared<CollisionWorld>(std::vector<Obstacle>{Box{{5, 1, 1}, {0.02, 10, 10}}});
            si->setStateValidityChecker(std::make_shared<SceneValidityChecker>(si, world, 0.05, position));
            si->setup();
            a = si->allocState();
            b = si->allocState();
            set(a, 0.5, 1.0);
            set(b, 9.5, 1.0);
        }
        ~World()
        {
            si->freeState(a);
            si->freeState(b);
        }
        static void set(ob::State *s, double x, double y)
        {
            s->as<ob::RealVectorStateSpace::StateType>()->values[0] = x;
            s->as<ob::RealVectorStateSpace::StateType>()->values[1] = y;
        }
    };
} // namespace

TEST(MotionValidators, SweptSphereRejectsASegmentThroughAThinWall)
{
    World w;
    SweptSphereMotionValidator exact(w.si, w.world, 0.05, w.position);
    EXPECT_FALSE(exact.checkMotion(w.a, w.b));
    std::pair<ob::State *, double> last{w.si->allocState(), 0.0};
    EXPECT_FALSE(exact.checkMotion(w.a, w.b, last));
    // The sphere stops 0.05 short of the wall's face at x = 4.99.
    EXPECT_NEAR(last.second, (4.94 - 0.5) / 9.0, 1e-4);
    EXPECT_NEAR(last.first->as<ob::RealVectorStateSpace::StateType>()->values[0], 4.94, 1e-3);
    w.si->freeState(last.first);
    World::set(w.b, 4.5, 1.5);
    EXPECT_TRUE(exact.checkMotion(w.a, w.b));
}

TEST(MotionValidators, DiscreteCheckAtTheResolutionSteps)
{
    World w;
    // 0.2 m steps from x = 0.5: 4.9, 5.1 - both clear of the wall by more than the radius.
    EXPECT_TRUE(ResolutionMotionValidator(w.si, w.world, 0.05, w.position, 0.2).checkMotion(w.a, w.b));
    // 0.01 m steps land on it.
    ResolutionMotionValidator fine(w.si, w.world, 0.05, w.position, 0.01);
    std::pair<ob::State *, double> last{nullptr, 0.0};
    EXPECT_FALSE(fine.checkMotion(w.a, w.b, last));
    EXPECT_NEAR(last.second * 9.0 + 0.5, 4.94, 0.011);
}

TEST(MotionValidators, RejectMotionsLeavingTheBounds)
{
    World w;
    World::set(w.b, 0.5, 12.0);
    EXPECT_FALSE(SweptSphereMotionValidator(w.si, w.world, 0.05, w.position).checkMotion(w.a, w.b));
    EXPECT_FALSE(ResolutionMotionValidator(w.si, w.world, 0.05, w.position, 0.1).checkMotion(w.a, w.b));
}
