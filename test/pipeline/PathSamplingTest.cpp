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

TEST(PathSampling, DensifyKeepsTheVerticesAndSplitsEachSegment)
{
    const auto si = test::planarWorld(5, 5, {});
    const auto dense =
        densify(test::polyline(si, {{0, 0}, {1, 0}, {1, 0.5}}), 0.3, ompl::base::plannerNonTerminatingCondition());
    // ceil(1 / 0.3) = 4 pieces, then ceil(0.5 / 0.3) = 2.
    ASSERT_EQ(dense.getStateCount(), 7u);
    EXPECT_EQ(test::xy(dense.getState(1)), std::make_pair(0.25, 0.0));
    EXPECT_EQ(test::xy(dense.getState(4)), std::make_pair(1.0, 0.0));
    EXPECT_EQ(test::xy(dense.getState(5)), std::make_pair(1.0, 0.25));
    EXPECT_EQ(test::xy(dense.getState(6)), std::make_pair(1.0, 0.5));
}
