// The analytic back end against FCL, its reference: random worlds of every
// primitive, random spheres and capsules, the same verdict wherever the
// clearance is not within 1e-6 of the radius (FCL's own narrow phase is
// iterative). CTOPPRM_DIFFERENTIAL_QUERIES sets the number of queries of
// each kind (default 8000; a long run: 2000000).

#include <ctopprm/scene/CollisionWorld.h>

#include "scene/PrimitiveDistance.h"

#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdlib>
#include <limits>

using namespace ctopprm::scene;
using V = Eigen::Vector3d;

namespace
{
    std::size_t queries()
    {
        const char *text = std::getenv("CTOPPRM_DIFFERENTIAL_QUERIES");
        return text != nullptr ? std::strtoul(text, nullptr, 10) : 8000;
    }

    std::vector<Obstacle> randomWorld(ompl::RNG &rng)
    {
        std::vector<Obstacle> world;
        auto point = [&] { return V(rng.uniformReal(0, 10), rng.uniformReal(0, 10), rng.uniformReal(0, 10)); };
        for (int i = 0; i < 30; ++i)
        {
            double q[4];
            rng.quaternion(q);
            const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
            world.push_back(Box{point(),
                                V(rng.uniformReal(0.05, 2), rng.uniformReal(0.05, 2), rng.uniformReal(0.05, 2)),
                                rotation.toRotationMatrix()});
        }
        for (int i = 0; i < 15; ++i)
        {
            const double z = rng.uniformReal(0, 8);
            world.push_back(Cylinder{{rng.uniformReal(0, 10), rng.uniformReal(0, 10)},
                                     rng.uniformReal(0.05, 1),
                                     z,
                                     z + rng.uniformReal(0.1, 3)});
        }
        for (int i = 0; i < 15; ++i)
            world.push_back(Sphere{point(), rng.uniformReal(0.05, 1)});
        return world;
    }

    double clearance(const std::vector<Obstacle> &world, const V &a, const V &b)
    {
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto &o : world)
            std::visit(
                [&](const auto &shape) {
                    if constexpr (!std::is_same_v<std::decay_t<decltype(shape)>, Mesh>)
                        nearest = std::min(nearest, segmentDistance(a, b, shape));
                },
                o);
        return nearest;
    }
} // namespace

TEST(CollisionBackends, AnalyticAgreesWithFclOnRandomSpheresAndCapsules)
{
    ompl::RNG rng(11);
    const std::size_t n = queries();
    for (int round = 0; round < 4; ++round)
    {
        const auto world = randomWorld(rng);
        const CollisionWorld analytic(world, CollisionBackend::Analytic);
        const CollisionWorld fcl(world, CollisionBackend::Fcl);
        std::size_t compared = 0, blocked = 0;
        for (std::size_t i = 0; i < n / 4; ++i)
        {
            const V a(rng.uniformReal(-1, 11), rng.uniformReal(-1, 11), rng.uniformReal(-1, 11));
            const V b =
                i % 2 == 0 ? a : V(a + V(rng.uniformReal(-3, 3), rng.uniformReal(-3, 3), rng.uniformReal(-3, 3)));
            const double radius = rng.uniformReal(0.02, 0.6);
            if (std::abs(clearance(world, a, b) - radius) < 1e-6)
                continue;
            const bool reference = i % 2 == 0 ? fcl.sphereFree(a, radius) : fcl.capsuleFree(a, b, radius);
            const bool tested = i % 2 == 0 ? analytic.sphereFree(a, radius) : analytic.capsuleFree(a, b, radius);
            ASSERT_EQ(tested, reference) << "round " << round << " query " << i << ": (" << a.transpose() << ") -> ("
                                         << b.transpose() << "), radius " << radius;
            ++compared;
            blocked += reference ? 0 : 1;
        }
        // Both verdicts occur often enough for the agreement to mean something.
        EXPECT_GT(blocked, compared / 10);
        EXPECT_LT(blocked, compared - compared / 10);
    }
}

TEST(CollisionBackends, DistancesAgreeWithFcl)
{
    ompl::RNG rng(5);
    const auto world = randomWorld(rng);
    const CollisionWorld analytic(world, CollisionBackend::Analytic);
    const CollisionWorld fcl(world, CollisionBackend::Fcl);
    for (int i = 0; i < 2000; ++i)
    {
        const V p(rng.uniformReal(-1, 11), rng.uniformReal(-1, 11), rng.uniformReal(-1, 11));
        EXPECT_NEAR(analytic.distance(p), fcl.distance(p), 1e-6) << p.transpose();
    }
}
