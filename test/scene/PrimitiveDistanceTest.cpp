#include "scene/PrimitiveDistance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>
#include <utility>

using namespace ctopprm::scene;
using V = Eigen::Vector3d;

namespace
{
    /// 20,000 random segments near each of \p shapes (a fifth along an
    /// axis, a fifth points, a fifth with the radius a rounding's width from
    /// the distance, the others at 0.3): segmentFarther answers exactly as
    /// the distance does. Returns how many answers were farther and nearer.
    template <typename Shape, std::size_t N>
    std::pair<int, int> fartherAnswersAsTheDistance(const Shape (&shapes)[N], std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        int farther = 0;
        int nearer = 0;
        int wrong = 0;
        for (const auto &shape : shapes)
            for (int trial = 0; trial < 20000; ++trial)
            {
                V a(coordinate(rng), coordinate(rng), coordinate(rng));
                V b(coordinate(rng), coordinate(rng), coordinate(rng));
                if (trial % 5 == 1)
                    b[trial % 3] = a[trial % 3];
                if (trial % 5 == 2)
                    b = a;
                double r = 0.3;
                if (trial % 5 == 3)
                    r = segmentDistance(a, b, shape) * (1.0 + (unit(rng) - 0.5) * 1e-15);
                const bool expected = segmentDistance(a, b, shape) > r;
                if (segmentFarther(a, b, shape, r) != expected && wrong++ == 0)
                    ADD_FAILURE() << "the first wrong answer: trial " << trial << ", (" << a.transpose() << ") -> ("
                                  << b.transpose() << "), radius " << r;
                (expected ? farther : nearer) += 1;
            }
        EXPECT_EQ(wrong, 0);
        return {farther, nearer};
    }
} // namespace

TEST(PrimitiveDistance, SegmentToAxisAlignedBoxAtItsClosestApproach)
{
    const Box unit{{0, 0, 0}, {2, 2, 2}};                                             // [-1, 1]^3
    EXPECT_DOUBLE_EQ(segmentDistance(V(3, 0, 0), V(3, 0, 0), unit), 2.0);             // a point off a face
    EXPECT_DOUBLE_EQ(segmentDistance(V(2, 2, 0), V(2, 2, 0), unit), std::sqrt(2.0));  // off an edge
    EXPECT_DOUBLE_EQ(segmentDistance(V(2, -5, 0), V(2, 5, 0), unit), 1.0);            // passing a face
    EXPECT_DOUBLE_EQ(segmentDistance(V(-5, 3, 3), V(5, 3, 3), unit), std::sqrt(8.0)); // passing an edge
    EXPECT_DOUBLE_EQ(segmentDistance(V(-5, 0, 0), V(5, 0, 0), unit), 0.0);            // through it
    EXPECT_DOUBLE_EQ(segmentDistance(V(0.5, 0, 0), V(0.5, 0, 0), unit), 0.0);         // inside
    // Diagonal past an edge, 1 above the top face: closest at the segment's middle, (2, 2, 2) - (1, 1, 1).
    EXPECT_NEAR(segmentDistance(V(4, 0, 2), V(0, 4, 2), unit), std::sqrt(3.0), 1e-12);
}

TEST(PrimitiveDistance, SegmentToRotatedBoxInTheBoxFrame)
{
    // A 2 x 2 x 2 box turned 45 degrees about z: its corner points along +x at x = sqrt(2).
    const Box turned{{0, 0, 0}, {2, 2, 2}, Eigen::AngleAxisd(M_PI / 4, V::UnitZ()).toRotationMatrix()};
    EXPECT_NEAR(segmentDistance(V(3, -1, 0), V(3, 1, 0), turned), 3.0 - std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(segmentDistance(V(1.5, 0, 0), V(1.5, 0, 0), turned), 1.5 - std::sqrt(2.0), 1e-12);
}

TEST(PrimitiveDistance, APointIsAsFarFromABoxAsFromItsNearestPointOfIt)
{
    // A state's check asks the distance of a point: in the box's frame, the
    // distance to the point clamped into the box; 0 inside it.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> coordinate(-4.0, 4.0);
    const Box boxes[] = {
        {{0.5, -0.2, 0.1}, {2.0, 1.0, 0.5}},
        {{0.5, -0.2, 0.1}, {2.0, 1.0, 0.5}, Eigen::AngleAxisd(0.9, V(1, -2, 0.5).normalized()).toRotationMatrix()}};
    for (const auto &box : boxes)
        for (int trial = 0; trial < 500; ++trial)
        {
            const V p(coordinate(rng), coordinate(rng), coordinate(rng));
            const V local = box.rotation.transpose() * (p - box.center);
            const V half = 0.5 * box.size;
            const double expected = (local - local.cwiseMax(-half).cwiseMin(half)).norm();
            EXPECT_NEAR(segmentDistance(p, p, box), expected, 1e-12) << "trial " << trial;
        }
    // A point that is not finite is never far (a check fails closed).
    const double infinity = std::numeric_limits<double>::infinity();
    for (const auto &box : boxes)
        EXPECT_EQ(segmentDistance(V(infinity, 0, 0), V(infinity, 0, 0), box), 0.0);
}

TEST(PrimitiveDistance, SegmentToVerticalCylinderBesideAndAboveIt)
{
    const Cylinder pole{{0, 0}, 0.5, 0, 2};
    // Planar motion at height 1, passing 2 from the axis: 1.5 from the surface.
    EXPECT_DOUBLE_EQ(segmentDistance(V(-3, 2, 1), V(3, 2, 1), pole), 1.5);
    EXPECT_DOUBLE_EQ(segmentDistance(V(-3, 0.2, 1), V(3, 0.2, 1), pole), 0.0);
    // Above the top cap: straight over the axis, 1 above it.
    EXPECT_NEAR(segmentDistance(V(-3, 0, 3), V(3, 0, 3), pole), 1.0, 1e-9);
    // Above and beside: from the rim (0.5, 0, 2) to (2, 0, 4) at the segment's end.
    EXPECT_NEAR(segmentDistance(V(2, 0, 4), V(2, 0, 6), pole), std::hypot(1.5, 2.0), 1e-9);
}

TEST(PrimitiveDistance, ACylindersFartherAnswersAsItsDistanceDoesBeyondItsHeight)
{
    // Segments and points above, below and across the ends of two poles, a
    // fifth with the radius a rounding's width from the distance: the
    // search that stops once the answer is known answers as the whole one.
    std::mt19937 rng(23);
    const Cylinder poles[] = {{{0.2, -0.1}, 0.5, -0.5, 0.5}, {{1.0, 1.0}, 0.05, 0.0, 2.5}};
    const auto [farther, nearer] = fartherAnswersAsTheDistance(poles, rng);
    EXPECT_GT(farther, 10000);
    EXPECT_GT(nearer, 5000);
    // A point over the top is as far as its distance to the rim.
    const Cylinder pole{{0, 0}, 0.5, 0, 2};
    EXPECT_DOUBLE_EQ(segmentDistance(V(1.5, 0, 3), V(1.5, 0, 3), pole), std::hypot(1.0, 1.0));
    EXPECT_FALSE(segmentFarther(V(-3, 0, 2.2), V(3, 0, 2.2), pole, 0.3));
    EXPECT_TRUE(segmentFarther(V(-3, 0, 2.4), V(3, 0, 2.4), pole, 0.3));
}

TEST(PrimitiveDistance, SegmentToSphere)
{
    const Sphere ball{{0, 0, 0}, 1};
    EXPECT_DOUBLE_EQ(segmentDistance(V(-2, 3, 0), V(2, 3, 0), ball), 2.0);
    EXPECT_DOUBLE_EQ(segmentDistance(V(2, 0, 0), V(5, 0, 0), ball), 1.0);
    EXPECT_DOUBLE_EQ(segmentDistance(V(-2, 0, 0), V(2, 0, 0), ball), 0.0);
}

TEST(PrimitiveDistance, BoundsOfARotatedBoxHoldItsCorners)
{
    const Box turned{{1, 2, 3}, {2, 2, 2}, Eigen::AngleAxisd(M_PI / 4, V::UnitZ()).toRotationMatrix()};
    const auto b = bounds(turned);
    EXPECT_NEAR(b.max.x(), 1 + std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(b.min.y(), 2 - std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(b.max.z(), 4, 1e-12);
}

TEST(PrimitiveDistance, SegmentFartherAnswersAsTheDistanceDoes)
{
    // Segments of every direction near boxes of every turn, many within a
    // hair of the radius, several along an axis (a zero direction
    // component), and ends that are not finite: farther exactly when the
    // distance exceeds the radius.
    std::mt19937 rng(17);
    const double radius = 0.3;
    const Box boxes[] = {
        {{0.5, -0.2, 0.1}, {2.0, 1.0, 0.5}},
        {{0.5, -0.2, 0.1}, {2.0, 1.0, 0.5}, Eigen::AngleAxisd(0.9, V(1, -2, 0.5).normalized()).toRotationMatrix()},
        {{0.0, 0.3, 0.0}, {2.0, 1e-12, 1.0}}}; // a sheet thinner than the test's margin
    const auto [farther, nearer] = fartherAnswersAsTheDistance(boxes, rng);
    EXPECT_GT(farther, 10000);
    EXPECT_GT(nearer, 10000);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double infinity = std::numeric_limits<double>::infinity();
    for (const auto &box : boxes)
    {
        EXPECT_FALSE(segmentFarther(V(nan, 50, 50), V(1, 50, 50), box, radius));
        EXPECT_FALSE(segmentFarther(V(infinity, 50, 50), V(1, 50, 50), box, radius));
        EXPECT_TRUE(segmentFarther(V(-5, 50, 50), V(5, 50, 50), box, radius));
    }
}
