#include "pipeline/RandomSource.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using ctopprm::RandomSource;

TEST(RandomSource, SameSeedGivesTheSameDrawsAndNearbySeedsOthers)
{
    RandomSource a(7), b(7), c(8);
    std::vector<double> drawsA, drawsB, drawsC;
    for (int i = 0; i < 100; ++i)
    {
        drawsA.push_back(a.uniform01());
        drawsB.push_back(b.uniform01());
        drawsC.push_back(c.uniform01());
    }
    EXPECT_EQ(drawsA, drawsB);
    int equal = 0;
    for (int i = 0; i < 100; ++i)
        equal += drawsA[i] == drawsC[i];
    EXPECT_EQ(equal, 0);
}

TEST(RandomSource, UniformDrawsFillTheirIntervalEvenly)
{
    RandomSource random(1);
    const int n = 100000;
    std::vector<int> tenths(10, 0);
    for (int i = 0; i < n; ++i)
    {
        const double x = random.uniformReal(-2.0, 3.0);
        ASSERT_GE(x, -2.0);
        ASSERT_LT(x, 3.0);
        ++tenths[static_cast<std::size_t>((x + 2.0) * 2.0)];
    }
    // Each tenth holds n/10 = 10,000 draws, give or take 95 (one sigma).
    for (int count : tenths)
        EXPECT_NEAR(count, n / 10, 500);
}

TEST(RandomSource, GaussianDrawsHaveMeanZeroAndUnitVariance)
{
    RandomSource random(2);
    const int n = 100000;
    double sum = 0.0;
    double squares = 0.0;
    int beyondTwoSigma = 0;
    for (int i = 0; i < n; ++i)
    {
        const double x = random.gaussian01();
        sum += x;
        squares += x * x;
        beyondTwoSigma += std::abs(x) > 2.0;
    }
    EXPECT_NEAR(sum / n, 0.0, 0.02);
    EXPECT_NEAR(squares / n, 1.0, 0.02);
    // 4.55 % of a normal lies beyond two sigma.
    EXPECT_NEAR(static_cast<double>(beyondTwoSigma) / n, 0.0455, 0.004);
}

TEST(RandomSource, QuaternionsAreUnitAndSpreadOverTheSphere)
{
    RandomSource random(3);
    const int n = 100000;
    double meanSquare[4] = {0, 0, 0, 0};
    for (int i = 0; i < n; ++i)
    {
        const auto q = random.quaternion();
        EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
        for (int k = 0; k < 4; ++k)
            meanSquare[k] += q[k] * q[k] / n;
    }
    // Uniform on the 3-sphere: each coordinate's square has mean 1/4.
    for (double m : meanSquare)
        EXPECT_NEAR(m, 0.25, 0.005);
}
