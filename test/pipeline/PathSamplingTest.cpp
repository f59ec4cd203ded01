#include "pipeline/PathSampling.h"

#include "TestWorlds.h"

#include <gtest/gtest.h>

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
