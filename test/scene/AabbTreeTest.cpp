#include "scene/AabbTree.h"

#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace ctopprm::scene;
using V = Eigen::Vector3d;

namespace
{
    /// Closed boxes share a point when they overlap on every axis.
    bool shareAPoint(const AlignedBox &a, const AlignedBox &b)
    {
        for (int i = 0; i < 3; ++i)
            if (a.min[i] > b.max[i] || b.min[i] > a.max[i])
                return false;
        return true;
    }

    std::vector<AlignedBox> randomBoxes(ompl::RNG &rng, int count)
    {
        std::vector<AlignedBox> boxes;
        for (int i = 0; i < count; ++i)
        {
            const V c(rng.uniformReal(0, 20), rng.uniformReal(0, 20), rng.uniformReal(0, 5));
            const V half(rng.uniformReal(0.05, 2.0), rng.uniformReal(0.05, 2.0), rng.uniformReal(0.05, 1.0));
            boxes.push_back({c - half, c + half});
        }
        // A wall across the world: in the bounds of every node on its side.
        boxes.push_back({V(0, 9.8, 0), V(20, 10.2, 5)});
        return boxes;
    }
} // namespace

TEST(AabbTree, VisitsEachOverlappingBoxOnceLikeABruteForceSearch)
{
    ompl::RNG rng(11);
    const auto boxes = randomBoxes(rng, 90);
    const AabbTree tree(boxes);
    for (int q = 0; q < 5000; ++q)
    {
        const V a(rng.uniformReal(-1, 21), rng.uniformReal(-1, 21), rng.uniformReal(-1, 6));
        const V b = a + V(rng.uniformReal(-4, 4), rng.uniformReal(-4, 4), rng.uniformReal(-1, 1));
        const AlignedBox query{a.cwiseMin(b), a.cwiseMax(b)};
        std::vector<std::uint32_t> seen;
        EXPECT_TRUE(tree.visitOverlapping(query, [&](std::uint32_t i) {
            seen.push_back(i);
            return true;
        }));
        std::vector<std::uint32_t> expected;
        for (std::uint32_t i = 0; i < boxes.size(); ++i)
            if (shareAPoint(query, boxes[i]))
                expected.push_back(i);
        std::sort(seen.begin(), seen.end());
        ASSERT_EQ(seen, expected) << "query " << q;
    }
}

TEST(AabbTree, CountsTouchingBoxesAsOverlapping)
{
    const std::vector<AlignedBox> boxes{{V(0, 0, 0), V(1, 1, 1)}, {V(2, 0, 0), V(3, 1, 1)}};
    const AabbTree tree(boxes);
    std::vector<std::uint32_t> seen;
    tree.visitOverlapping({V(1, 1, 1), V(1.5, 2, 2)}, [&](std::uint32_t i) {
        seen.push_back(i);
        return true;
    });
    EXPECT_EQ(seen, (std::vector<std::uint32_t>{0}));
}

TEST(AabbTree, StopsWhenTheVisitSaysSo)
{
    ompl::RNG rng(3);
    const auto boxes = randomBoxes(rng, 40);
    const AabbTree tree(boxes);
    std::size_t visits = 0;
    const AlignedBox everything{V(-1, -1, -1), V(21, 21, 6)};
    EXPECT_FALSE(tree.visitOverlapping(everything, [&](std::uint32_t) { return ++visits < 3; }));
    EXPECT_EQ(visits, 3u);
    EXPECT_TRUE(AabbTree({}).visitOverlapping(everything, [](std::uint32_t) { return false; }));
}
