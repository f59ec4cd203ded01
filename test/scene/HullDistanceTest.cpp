#include "scene/HullDistance.h"

#include "scene/PrimitiveDistance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <random>

using namespace ctopprm::scene;
using V = Eigen::Vector3d;

TEST(HullDistance, CertifiesAHullFartherThanTheRadiusAndNoCloser)
{
    const Box unit{{0, 0, 0}, {1, 1, 1}}; // [-0.5, 0.5]^3
    // A triangle whose nearest points lie on x = 2: 1.5 from the box's face.
    const std::array<V, 3> triangle{V(2, -1, 0), V(3, 1, 0), V(2, 1, 0.5)};
    EXPECT_TRUE(hullFarther(triangle.data(), 3, unit, 1.49));
    EXPECT_FALSE(hullFarther(triangle.data(), 3, unit, 1.51));
    // A tetrahedron round the box is never clear of it.
    const std::array<V, 4> around{V(-3, -3, -3), V(5, -3, -3), V(-3, 5, -3), V(-3, -3, 5)};
    EXPECT_FALSE(hullFarther(around.data(), 4, unit, 0.0));
    // One point: its own distance, here sqrt(2) from an edge.
    const V offEdge(1.5, 1.5, 0);
    EXPECT_TRUE(hullFarther(&offEdge, 1, unit, 1.41));
    EXPECT_FALSE(hullFarther(&offEdge, 1, unit, 1.42));
}

TEST(HullDistance, SpheresAndTheSidesOfCylindersAtTheirDistance)
{
    const Sphere ball{{0, 0, 0}, 1.0};
    const std::array<V, 2> segment{V(3, -2, 0), V(3, 2, 0)}; // 2 from the ball's surface
    EXPECT_TRUE(hullFarther(segment.data(), 2, ball, 1.99));
    EXPECT_FALSE(hullFarther(segment.data(), 2, ball, 2.01));
    // Beside a vertical cylinder of radius 0.5, within its height: 1.5 away.
    const Cylinder pole{{0, 0}, 0.5, 0.0, 2.0};
    const std::array<V, 3> planar{V(2, -1, 1), V(2, 1, 1), V(4, 0, 1)};
    EXPECT_TRUE(hullFarther(planar.data(), 3, pole, 1.49));
    EXPECT_FALSE(hullFarther(planar.data(), 3, pole, 1.51));
}

TEST(HullDistance, AHullRoundAPoleIsNotClearOfIt)
{
    // Within the pole's height, its axis inside the triangle's shadow and
    // more than 2 from each of its edges.
    const Cylinder pole{{0, 0}, 0.1, 0.0, 3.0};
    const std::array<V, 3> around{V(5, 0, 1), V(-3, 5, 1.2), V(-3, -5, 0.8)};
    EXPECT_FALSE(hullFarther(around.data(), 3, pole, 0.1));
    const std::array<V, 4> tetrahedron{V(5, 0, 1), V(-3, 5, 1.2), V(-3, -5, 0.8), V(4, 4, 2)};
    EXPECT_FALSE(hullFarther(tetrahedron.data(), 4, pole, 0.1));
    // Beside it, 2.9 from its side: shown at that distance.
    const std::array<V, 3> beside{V(3, -1, 1), V(3, 1, 2), V(5, 0, 0.5)};
    EXPECT_TRUE(hullFarther(beside.data(), 3, pole, 2.89));
    EXPECT_FALSE(hullFarther(beside.data(), 3, pole, 2.91));
}

TEST(HullDistance, BesideAPoleTheNearestCornerOrSideAnswers)
{
    // Within the pole's height: the shadows' nearest point to the axis is a
    // corner, 2 sqrt(2) from it, or inside a side, 2 from it.
    const Cylinder pole{{0, 0}, 0.5, 0.0, 2.0};
    const std::array<V, 4> corner{V(2, 2, 1), V(4, 2, 1.5), V(2, 4, 0.5), V(5, 5, 1)};
    const double cornerGap = 2.0 * std::sqrt(2.0) - 0.5;
    EXPECT_TRUE(hullFarther(corner.data(), 4, pole, cornerGap - 0.01));
    EXPECT_FALSE(hullFarther(corner.data(), 4, pole, cornerGap + 0.01));
    const std::array<V, 4> side{V(-3, 2, 1), V(3, 2, 1.5), V(-3, 4, 0.5), V(3, 4, 1)};
    EXPECT_TRUE(hullFarther(side.data(), 4, pole, 1.49));
    EXPECT_FALSE(hullFarther(side.data(), 4, pole, 1.51));
    // A corner inside the pole's reach refuses the hull whatever the others.
    const std::array<V, 3> reaching{V(0.6, 0, 1), V(9, 9, 1), V(9, -9, 1)};
    EXPECT_FALSE(hullFarther(reaching.data(), 3, pole, 0.2));
}

TEST(HullDistance, EveryPointOfACertifiedHullIsClear)
{
    // Random hulls round random shapes: no certified hull has a point
    // within the radius (the segment distances say so), and boxes and
    // spheres clear by a margin are certified.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto point = [&] { return V(coordinate(rng), coordinate(rng), coordinate(rng)); };
    const Box box{
        {0.2, -0.1, 0.3}, {1.0, 0.6, 1.4}, Eigen::AngleAxisd(0.7, V(1, 2, 3).normalized()).toRotationMatrix()};
    const Cylinder cylinder{{0.1, 0.2}, 0.6, -0.8, 0.9};
    const Sphere sphere{{-0.2, 0.1, 0.0}, 0.7};
    int certified = 0;
    int clearByMargin = 0;
    int clearCertified = 0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        const std::size_t count = 1 + static_cast<std::size_t>(trial % 4);
        std::array<V, 4> hull;
        for (std::size_t i = 0; i < count; ++i)
            hull[i] = point();
        const double radius = 0.3 * unit(rng);
        auto check = [&](const auto &shape, bool exact) {
            const bool shown = hullFarther(hull.data(), count, shape, radius);
            double nearest = 1e9;
            for (int k = 0; k < 400; ++k)
            {
                std::array<double, 4> w{};
                double sum = 0.0;
                for (std::size_t i = 0; i < count; ++i)
                    sum += (w[i] = -std::log(1.0 - unit(rng)));
                V p = V::Zero();
                for (std::size_t i = 0; i < count; ++i)
                    p += (w[i] / sum) * hull[i];
                nearest = std::min(nearest, segmentDistance(p, p, shape));
            }
            for (std::size_t i = 0; i < count; ++i)
                nearest = std::min(nearest, segmentDistance(hull[i], hull[i], shape));
            if (shown)
            {
                ++certified;
                EXPECT_GT(nearest, radius) << "trial " << trial;
            }
            if (exact && nearest > radius + 0.05)
            {
                ++clearByMargin;
                clearCertified += shown ? 1 : 0;
            }
        };
        check(box, true);
        check(cylinder, false);
        check(sphere, true);
    }
    EXPECT_GT(certified, 1000);
    // Sampled nearest points overstate the distance a little: a few hulls
    // clear by the margin in the samples are not clear in fact.
    EXPECT_GE(clearCertified, clearByMargin * 98 / 100);
}
