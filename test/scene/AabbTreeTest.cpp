#include "scene/AabbTree.h"

#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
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

    /// Asks the tree over \p boxes \p queries random boxes of up to \p reach
    /// across and expects the boxes a brute-force search finds, each once.
    void expectBruteForceAnswers(const std::vector<AlignedBox> &boxes, ompl::RNG &rng, int queries, const V &reach)
    {
        const AabbTree tree(boxes);
        for (int q = 0; q < queries; ++q)
        {
            const V a(rng.uniformReal(-1, 21), rng.uniformReal(-1, 21), rng.uniformReal(-1, 6));
            const V b = a + V(rng.uniformReal(-reach.x(), reach.x()), rng.uniformReal(-reach.y(), reach.y()),
                              rng.uniformReal(-reach.z(), reach.z()));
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
} // namespace

TEST(AabbTree, VisitsEachOverlappingBoxOnceLikeABruteForceSearch)
{
    ompl::RNG rng(11);
    expectBruteForceAnswers(randomBoxes(rng, 90), rng, 5000, V(4, 4, 1));
}

TEST(AabbTree, FindsLongBoxesOfEverySizeAmongSmallOnes)
{
    // Floors, walls and poles of every length along every axis, nested so
    // that some are long in each node they pass through.
    ompl::RNG rng(5);
    auto boxes = randomBoxes(rng, 200);
    for (int i = 0; i < 300; ++i)
    {
        const int axis = i % 3;
        const double length = 20.0 / static_cast<double>(1 + i / 3);
        V min(rng.uniformReal(0, 20), rng.uniformReal(0, 20), rng.uniformReal(0, 5));
        V max = min + V::Constant(0.1);
        min[axis] = rng.uniformReal(-1, 1);
        max[axis] = min[axis] + length;
        boxes.push_back({min, max});
    }
    expectBruteForceAnswers(boxes, rng, 3000, V(3, 3, 1));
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

TEST(AabbTree, TellsApartBoxesCloserThanAFloatsPrecision)
{
    // 1e-9 apart at 1000: the same float, so only the double test tells them apart.
    const std::vector<AlignedBox> boxes{{V(1000, 0, 0), V(1001, 1, 1)}, {V(998, 0, 0), V(999, 1, 1)}};
    const AabbTree tree(boxes);
    std::vector<std::uint32_t> seen;
    tree.visitOverlapping({V(999 + 1e-9, 0, 0), V(1000 - 1e-9, 1, 1)}, [&](std::uint32_t i) {
        seen.push_back(i);
        return true;
    });
    EXPECT_TRUE(seen.empty());
    tree.visitOverlapping({V(1000 - 1e-9, 0, 0), V(1000, 1, 1)}, [&](std::uint32_t i) {
        seen.push_back(i);
        return true;
    });
    EXPECT_EQ(seen, (std::vector<std::uint32_t>{0}));
}

TEST(AabbTree, FindsBoxesBeyondTheRangeOfAFloat)
{
    ompl::RNG rng(7);
    auto boxes = randomBoxes(rng, 20);
    const auto wide = static_cast<std::uint32_t>(boxes.size());
    const std::uint32_t far = wide + 1;
    boxes.push_back({V(-1e300, 2, 2), V(1e300, 3, 3)});
    boxes.push_back({V(1e39, 0, 0), V(2e39, 1, 1)});
    const AabbTree tree(boxes);
    std::vector<std::uint32_t> seen;
    tree.visitOverlapping({V(1.5e39, 0.5, 0.5), V(1.5e39, 0.5, 0.5)}, [&](std::uint32_t i) {
        seen.push_back(i);
        return true;
    });
    EXPECT_EQ(seen, (std::vector<std::uint32_t>{far}));
    seen.clear();
    tree.visitOverlapping({V(-1e299, 2.5, 2.5), V(-1e299, 2.5, 2.5)}, [&](std::uint32_t i) {
        seen.push_back(i);
        return true;
    });
    EXPECT_EQ(seen, (std::vector<std::uint32_t>{wide}));
}

TEST(AabbTree, TakesACoordinateThatIsNotANumberToOverlapOnItsAxis)
{
    // A state that is not finite must reach the exact tests, which fail closed.
    ompl::RNG rng(9);
    const auto boxes = randomBoxes(rng, 60);
    const AabbTree tree(boxes);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const AlignedBox &query : {AlignedBox{V(nan, 1, 1), V(nan, 3, 2)}, AlignedBox{V(5, nan, nan), V(5, nan, nan)},
                                    AlignedBox{V::Constant(nan), V::Constant(nan)}})
    {
        std::vector<std::uint32_t> seen;
        tree.visitOverlapping(query, [&](std::uint32_t i) {
            seen.push_back(i);
            return true;
        });
        std::sort(seen.begin(), seen.end());
        std::vector<std::uint32_t> expected;
        for (std::uint32_t i = 0; i < boxes.size(); ++i)
            if (shareAPoint(query, boxes[i]))
                expected.push_back(i);
        EXPECT_FALSE(expected.empty());
        EXPECT_EQ(seen, expected);
    }
}
