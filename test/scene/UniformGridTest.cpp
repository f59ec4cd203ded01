#include "scene/UniformGrid.h"

#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace ctopprm::scene;
using V = Eigen::Vector3d;

namespace
{
    bool overlaps(const AlignedBox &a, const AlignedBox &b)
    {
        return !((a.min.array() > b.max.array()).any() || (a.max.array() < b.min.array()).any());
    }
} // namespace

TEST(UniformGrid, VisitsEachOverlappingBoxOnceLikeABruteForceSearch)
{
    ompl::RNG rng(7);
    std::vector<AlignedBox> boxes;
    // Small boxes, and walls as large as the world, listed in many cells.
    for (int i = 0; i < 60; ++i)
    {
        const V c(rng.uniformReal(0, 20), rng.uniformReal(0, 20), rng.uniformReal(0, 5));
        const V half(rng.uniformReal(0.05, 1.0), rng.uniformReal(0.05, 1.0), rng.uniformReal(0.05, 1.0));
        boxes.push_back({c - half, c + half});
    }
    boxes.push_back({V(0, 9.8, 0), V(20, 10.2, 5)});
    boxes.push_back({V(9.8, 0, 0), V(10.2, 20, 5)});
    const UniformGrid grid(boxes);
    std::size_t answered = 0;
    for (int q = 0; q < 20000; ++q)
    {
        const V p(rng.uniformReal(-1, 21), rng.uniformReal(-1, 21), rng.uniformReal(-1, 6));
        const V r = V::Constant(rng.uniformReal(0.0, 0.6));
        const AlignedBox query{p - r, p + r};
        std::vector<std::uint32_t> seen;
        const auto done = grid.visitOverlapping(query, [&](std::uint32_t b) {
            seen.push_back(b);
            return true;
        });
        if (!done)
        {
            EXPECT_TRUE(seen.empty());
            continue;
        }
        ++answered;
        EXPECT_TRUE(*done);
        std::vector<std::uint32_t> expected;
        for (std::uint32_t b = 0; b < boxes.size(); ++b)
            if (overlaps(query, boxes[b]))
                expected.push_back(b);
        std::sort(seen.begin(), seen.end());
        ASSERT_EQ(seen, expected) << "query " << q;
    }
    // Most spheres of this size meet at most eight cells: the grid answered.
    EXPECT_GT(answered, 10000u);
}

TEST(UniformGrid, StopsWhenTheVisitSaysSoAndDeclinesLargeQueries)
{
    const std::vector<AlignedBox> boxes{{V(0, 0, 0), V(1, 1, 1)}, {V(0.5, 0.5, 0.5), V(2, 2, 2)}};
    const UniformGrid grid(boxes);
    int visits = 0;
    const auto stopped = grid.visitOverlapping({V(0.7, 0.7, 0.7), V(0.8, 0.8, 0.8)}, [&](std::uint32_t) {
        ++visits;
        return false;
    });
    ASSERT_TRUE(stopped);
    EXPECT_FALSE(*stopped);
    EXPECT_EQ(visits, 1);
    EXPECT_FALSE(grid.visitOverlapping({V(-5, -5, -5), V(5, 5, 5)}, [](std::uint32_t) { return true; }));
    const UniformGrid empty({});
    EXPECT_EQ(empty.visitOverlapping({V(0, 0, 0), V(1, 1, 1)}, [](std::uint32_t) { return false; }), true);
}
