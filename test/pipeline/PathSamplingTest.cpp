#include "pipeline/PathSampling.h"

#include "TestWorlds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <vector>

using namespace ctopprm;

TEST(PathSampling, SamplesEvenlyByArcLengthAcrossCorners)
{
    const auto si = test::planarWorld(5, 5, {});
    const auto path = test::polyline(si, {{0, 0}, {2, 0}, {2, 2}});
    const ArcLengthSamples samples(path, 5);
    ASSERT_EQ(samples.size(), 5u);
    const std::vector<std::pair<double, double>> expected{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}};
    ompl::base::State *s = si->allocState();
    for (std::size_t i = 0; i < 5; ++i)
    {
        samples.state(i, s);
        EXPECT_NEAR(test::xy(s).first, expected[i].first, 1e-12) << i;
        EXPECT_NEAR(test::xy(s).second, expected[i].second, 1e-12) << i;
    }
    si->freeState(s);
}

TEST(PathSampling, OnSegmentGivesTheSamplesOfTheSegmentThatHoldsOne)
{
    const auto si = test::planarWorld(5, 5, {});
    // Segments of length 2, 1 and 1: 9 samples 0.5 apart, the vertices at 0, 4, 6 and 8.
    const auto path = test::polyline(si, {{0, 0}, {2, 0}, {2, 1}, {3, 1}});
    const ArcLengthSamples samples(path, 9);
    // A sample on a vertex starts the segment after it; the last one ends the path.
    using Run = std::pair<std::size_t, std::size_t>;
    const std::vector<Run> expected{{0, 3}, {0, 3}, {0, 3}, {0, 3}, {4, 5}, {4, 5}, {6, 8}, {6, 8}, {6, 8}};
    for (std::size_t k = 0; k < expected.size(); ++k)
        EXPECT_EQ(samples.onSegment(k), expected[k]) << k;
    // Asked out of order, the same.
    EXPECT_EQ(samples.onSegment(7), Run(6, 8));
    EXPECT_EQ(samples.onSegment(1), Run(0, 3));
    // Samples that fall between vertices.
    const ArcLengthSamples coarse(path, 4);
    EXPECT_EQ(coarse.onSegment(0), Run(0, 1));
    EXPECT_EQ(coarse.onSegment(2), Run(2, 2));
    EXPECT_EQ(coarse.onSegment(3), Run(3, 3));
    const auto point = test::polyline(si, {{1, 1}});
    EXPECT_EQ(ArcLengthSamples(point, 4).onSegment(2), Run(0, 3));
}

TEST(PathSampling, DensePointsKeepTheVerticesAndSplitEachSegment)
{
    const auto si = test::planarWorld(5, 5, {});
    const auto path = test::polyline(si, {{0, 0}, {1, 0}, {1, 0.5}});
    const DensePoints dense(path, 0.3);
    // ceil(1 / 0.3) = 4 pieces, then ceil(0.5 / 0.3) = 2.
    ASSERT_EQ(dense.size(), 7u);
    const std::vector<std::pair<double, double>> expected{{0, 0},   {0.25, 0},   {0.5, 0},  {0.75, 0},
                                                          {1.0, 0}, {1.0, 0.25}, {1.0, 0.5}};
    auto *s = si->allocState();
    for (std::size_t k = 0; k < dense.size(); ++k)
    {
        dense.state(k, s);
        EXPECT_EQ(test::xy(s), expected[k]) << k;
    }
    si->freeState(s);
}

TEST(PathSampling, DensePointsOfAPathOfOneStateAreThatState)
{
    const auto si = test::planarWorld(5, 5, {});
    const auto path = test::polyline(si, {{2, 3}});
    const DensePoints dense(path, 0.3);
    ASSERT_EQ(dense.size(), 1u);
    auto *s = si->allocState();
    dense.state(0, s);
    EXPECT_EQ(test::xy(s), std::make_pair(2.0, 3.0));
    si->freeState(s);
}

TEST(PathSampling, SamplesAndPointsDoNotDependOnTheOrderTheyAreAskedIn)
{
    // Segments of very different lengths, a repeated vertex and enough
    // vertices that a stride of samples skips many: a sample's segment is
    // searched from the last one's, forwards or backwards.
    const auto si = test::planarWorld(20, 20, {});
    std::vector<std::pair<double, double>> corners{{0, 0}, {0.1, 0}, {0.1, 0}};
    for (int i = 1; i <= 30; ++i)
        corners.emplace_back(0.1 + 0.5 * i, i % 2 == 0 ? 0.0 : (i % 3 == 0 ? 3.0 : 0.2));
    const auto path = test::polyline(si, corners);
    const ArcLengthSamples samples(path, 97);
    const DensePoints dense(path, 0.25);
    auto inOrder = [&](std::vector<std::size_t> order) {
        std::vector<std::pair<double, double>> sampled(samples.size());
        std::vector<std::pair<double, double>> points(dense.size());
        std::vector<std::size_t> vertices(dense.size());
        auto *s = si->allocState();
        for (const auto k : order)
        {
            if (k < samples.size())
            {
                samples.state(k, s);
                sampled[k] = test::xy(s);
            }
            if (k < dense.size())
            {
                dense.state(k, s);
                points[k] = test::xy(s);
                vertices[k] = dense.vertexAt(k);
            }
        }
        si->freeState(s);
        return std::make_tuple(sampled, points, vertices);
    };
    const std::size_t n = std::max(samples.size(), dense.size());
    std::vector<std::size_t> forwards(n);
    for (std::size_t k = 0; k < n; ++k)
        forwards[k] = k;
    const std::vector<std::size_t> backwards(forwards.rbegin(), forwards.rend());
    // Far jumps forwards and back, each index once.
    std::vector<std::size_t> strided;
    for (std::size_t step : {37u, 5u, 1u})
        for (std::size_t k = 0; k < n; k += step)
            if (std::find(strided.begin(), strided.end(), k) == strided.end())
                strided.push_back(k);
    const auto expected = inOrder(forwards);
    EXPECT_EQ(inOrder(backwards), expected);
    EXPECT_EQ(inOrder(strided), expected);
    // The vertex of each point, as a search over every vertex finds it.
    const auto &vertices = std::get<2>(expected);
    for (std::size_t k = 0; k < dense.size(); ++k)
    {
        std::size_t v = 0;
        while (v + 1 < path.getStateCount() && dense.vertexPoint(v + 1) <= k)
            ++v;
        EXPECT_EQ(vertices[k], v) << k;
    }
}
