#include <ctopprm/scene/ResolutionMotionValidator.h>
#include <ctopprm/scene/SceneValidityChecker.h>
#include <ctopprm/scene/SweptSphereMotionValidator.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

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

TEST(MotionValidators, UninflatedDiscreteCheckAtTheResolutionSteps)
{
    World w;
    constexpr auto none = ResolutionMotionValidator::Inflation::None;
    // 0.2 m steps from x = 0.5: 4.9, 5.1 - both clear of the wall by more than the radius.
    EXPECT_TRUE(ResolutionMotionValidator(w.si, w.world, 0.05, w.position, 0.2, none).checkMotion(w.a, w.b));
    // 0.01 m steps land on it.
    ResolutionMotionValidator fine(w.si, w.world, 0.05, w.position, 0.01, none);
    std::pair<ob::State *, double> last{nullptr, 0.0};
    EXPECT_FALSE(fine.checkMotion(w.a, w.b, last));
    EXPECT_NEAR(last.second * 9.0 + 0.5, 4.94, 0.011);
}

TEST(MotionValidators, OnlyTheSweptSphereSaysAPieceOfAMotionItPassesPassesToo)
{
    World w;
    constexpr auto none = ResolutionMotionValidator::Inflation::None;
    const ResolutionMotionValidator coarse(w.si, w.world, 0.05, w.position, 0.2, none);
    const ResolutionMotionValidator inflated(w.si, w.world, 0.05, w.position, 0.2,
                                             ResolutionMotionValidator::Inflation::Exact);
    EXPECT_FALSE(coarse.checksMotionsExactly());
    EXPECT_FALSE(inflated.checksMotionsExactly());
    // Why: the coarse check passes x = 0.5 .. 9.5 (its steps miss the wall)
    // but not the piece from x = 0.6, whose steps land on it at x = 5.0.
    ASSERT_TRUE(coarse.checkMotion(w.a, w.b));
    ob::ScopedState<> piece(w.si);
    World::set(piece.get(), 0.6, 1.0);
    EXPECT_FALSE(coarse.checkMotion(piece.get(), w.b));

    const SweptSphereMotionValidator exact(w.si, w.world, 0.05, w.position);
    EXPECT_TRUE(exact.checksMotionsExactly());
    ompl::RNG rng(11);
    ob::ScopedState<> a(w.si), b(w.si), p(w.si), q(w.si);
    int passed = 0;
    for (int i = 0; i < 5000; ++i)
    {
        World::set(a.get(), rng.uniformReal(0, 10), rng.uniformReal(0, 2));
        World::set(b.get(), rng.uniformReal(0, 10), rng.uniformReal(0, 2));
        if (!exact.checkMotion(a.get(), b.get()))
            continue;
        ++passed;
        const double s = rng.uniform01();
        const double t = rng.uniform01();
        w.si->getStateSpace()->interpolate(a.get(), b.get(), std::min(s, t), p.get());
        w.si->getStateSpace()->interpolate(a.get(), b.get(), std::max(s, t), q.get());
        EXPECT_TRUE(exact.checkMotion(p.get(), q.get())) << "motion " << i;
    }
    EXPECT_GT(passed, 1000);
}

TEST(MotionValidators, RejectMotionsLeavingTheBounds)
{
    World w;
    World::set(w.b, 0.5, 12.0);
    EXPECT_FALSE(SweptSphereMotionValidator(w.si, w.world, 0.05, w.position).checkMotion(w.a, w.b));
    for (const auto inflation :
         {ResolutionMotionValidator::Inflation::Exact, ResolutionMotionValidator::Inflation::None})
        EXPECT_FALSE(ResolutionMotionValidator(w.si, w.world, 0.05, w.position, 0.1, inflation).checkMotion(w.a, w.b));
}

TEST(MotionValidators, InflatedDiscreteCheckAcceptsOnlyMotionsClearOfEveryObstacle)
{
    // Random short motions past a small sphere and a box corner, with a
    // resolution as coarse as the robot: the capsule query is the truth.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0, 4);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    const RobotPosition position{2, 1.0};
    auto world =
        std::make_shared<CollisionWorld>(std::vector<Obstacle>{Sphere{{1, 1, 1}, 0.05}, Box{{3, 3, 1}, {1, 1, 2}}});
    const double radius = 0.2;
    const double resolution = 0.2;
    si->setStateValidityChecker(std::make_shared<SceneValidityChecker>(si, world, radius, position));
    si->setup();
    const SweptSphereMotionValidator exact(si, world, radius, position);
    const ResolutionMotionValidator inflated(si, world, radius, position, resolution,
                                             ResolutionMotionValidator::Inflation::Exact);
    const ResolutionMotionValidator paper(si, world, radius, position, resolution,
                                          ResolutionMotionValidator::Inflation::None);
    ompl::RNG rng(7);
    ob::ScopedState<> a(si), b(si);
    int inflatedAccepts = 0, paperGrazes = 0;
    for (int i = 0; i < 20000; ++i)
    {
        const double angle = rng.uniformReal(0, 2 * M_PI);
        const double length = rng.uniformReal(0.05, 1.0);
        a[0] = rng.uniformReal(0.3, 3.0);
        a[1] = rng.uniformReal(0.3, 3.0);
        b[0] = a[0] + length * std::cos(angle);
        b[1] = a[1] + length * std::sin(angle);
        if (!si->isValid(a.get()) || !si->isValid(b.get()))
            continue;
        const bool truth = exact.checkMotion(a.get(), b.get());
        if (inflated.checkMotion(a.get(), b.get()))
        {
            ++inflatedAccepts;
            EXPECT_TRUE(truth) << "(" << a[0] << ", " << a[1] << ") -> (" << b[0] << ", " << b[1] << ")";
        }
        paperGrazes += paper.checkMotion(a.get(), b.get()) && !truth;
    }
    // Both sides of the comparison happen: the inflated check accepts
    // motions, and the paper's check accepts some that touch an obstacle.
    EXPECT_GT(inflatedAccepts, 5000);
    EXPECT_GT(paperGrazes, 10);
}

TEST(MotionValidators, InflatedDiscreteCheckAcceptsAMotionOfNoLengthAtAValidState)
{
    World w;
    World::set(w.b, 4.93, 1.0); // 0.06 from the wall's face: valid, but within the inflated radius
    ASSERT_TRUE(w.si->isValid(w.b));
    const ResolutionMotionValidator inflated(w.si, w.world, 0.05, w.position, 0.2,
                                             ResolutionMotionValidator::Inflation::Exact);
    EXPECT_TRUE(inflated.checkMotion(w.b, w.b));
}

TEST(MotionValidators, DiscreteCheckRefusesANonPositiveResolution)
{
    World w;
    EXPECT_THROW(
        ResolutionMotionValidator(w.si, w.world, 0.05, w.position, 0.0, ResolutionMotionValidator::Inflation::Exact),
        std::invalid_argument);
}

namespace
{
    using Corners = std::vector<std::pair<double, double>>;

    /// checkHull() of the states at \p corners of World's plane.
    bool certifies(const ob::MotionValidator &validator, const World &w, const Corners &corners)
    {
        std::vector<ob::ScopedState<>> states;
        for (const auto &[x, y] : corners)
        {
            states.emplace_back(w.si);
            World::set(states.back().get(), x, y);
        }
        std::vector<const ob::State *> raw;
        for (const auto &s : states)
            raw.push_back(s.get());
        return dynamic_cast<const ctopprm::HullValidator &>(validator).checkHull(raw.data(), raw.size());
    }

    /// Motions between random points of triangle \p t all pass \p validator.
    void expectEveryMotionWithinPasses(const ob::MotionValidator &validator, const World &w, const Corners &t)
    {
        ompl::RNG rng(3);
        ob::ScopedState<> p(w.si), q(w.si);
        auto inside = [&](ob::ScopedState<> &s) {
            const double u = rng.uniform01();
            const double v = rng.uniform01() * (1.0 - u);
            World::set(s.get(), t[0].first + u * (t[1].first - t[0].first) + v * (t[2].first - t[0].first),
                       t[0].second + u * (t[1].second - t[0].second) + v * (t[2].second - t[0].second));
        };
        for (int i = 0; i < 1000; ++i)
        {
            inside(p);
            inside(q);
            EXPECT_TRUE(validator.checkMotion(p.get(), q.get()));
        }
    }
} // namespace

TEST(MotionValidators, SweptSphereCertifiesOnlyHullsWhoseMotionsItPasses)
{
    World w;
    const SweptSphereMotionValidator exact(w.si, w.world, 0.05, w.position);
    // Left of the wall (its face at x = 4.99, the robot 0.05 round).
    const Corners left{{0.5, 0.2}, {4.9, 1.0}, {1.0, 1.9}};
    EXPECT_TRUE(certifies(exact, w, left));
    EXPECT_TRUE(certifies(exact, w, {{0.5, 0.2}, {4.9, 1.0}, {1.0, 1.9}, {4.0, 1.8}}));
    // Within the radius of the wall, across it, and out of the bounds.
    EXPECT_FALSE(certifies(exact, w, {{0.5, 0.2}, {4.95, 1.0}, {1.0, 1.9}}));
    EXPECT_FALSE(certifies(exact, w, {{4.0, 0.5}, {6.0, 0.5}, {5.0, 1.5}}));
    EXPECT_FALSE(certifies(exact, w, {{0.5, 0.2}, {4.0, 1.0}, {1.0, 12.0}}));
    EXPECT_THROW(exact.checkHull(nullptr, 0), std::invalid_argument);
    expectEveryMotionWithinPasses(exact, w, left);
}

TEST(MotionValidators, NoHullIsCertifiedWhereFclAnswers)
{
    // FCL's back end (and any world with meshes) gives no certificates:
    // the planner then checks motion by motion.
    auto fcl =
        std::make_shared<CollisionWorld>(std::vector<Obstacle>{Box{{5, 1, 1}, {0.02, 10, 10}}}, CollisionBackend::Fcl);
    const std::array<Eigen::Vector3d, 3> far{Eigen::Vector3d(0.5, 0.2, 1), Eigen::Vector3d(1, 0.2, 1),
                                             Eigen::Vector3d(0.5, 1, 1)};
    EXPECT_FALSE(fcl->hullFree(far.data(), far.size(), 0.05));
    const CollisionWorld analytic(std::vector<Obstacle>{Box{{5, 1, 1}, {0.02, 10, 10}}});
    EXPECT_TRUE(analytic.hullFree(far.data(), far.size(), 0.05));
}

TEST(MotionValidators, DiscreteCheckCertifiesHullsClearOfItsLargestSphere)
{
    World w;
    // Interior spheres of radius hypot(0.05, 0.1) = 0.112 every 0.2 m: a
    // hull reaching x = 4.9 is 0.09 from the wall's face, clear of the robot
    // (the swept-sphere validator certifies it) but not of those spheres.
    const ResolutionMotionValidator inflated(w.si, w.world, 0.05, w.position, 0.2,
                                             ResolutionMotionValidator::Inflation::Exact);
    const ResolutionMotionValidator paper(w.si, w.world, 0.05, w.position, 0.2,
                                          ResolutionMotionValidator::Inflation::None);
    EXPECT_FALSE(certifies(inflated, w, {{0.5, 0.2}, {4.9, 1.0}, {1.0, 1.9}}));
    EXPECT_TRUE(certifies(paper, w, {{0.5, 0.2}, {4.9, 1.0}, {1.0, 1.9}}));
    const Corners clear{{0.5, 0.2}, {4.85, 1.0}, {1.0, 1.9}};
    EXPECT_TRUE(certifies(inflated, w, clear));
    expectEveryMotionWithinPasses(inflated, w, clear);
}
