#include "pipeline/SeededSampler.h"

#include "TestWorlds.h"

#include <ompl/base/spaces/SE2StateSpace.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace ctopprm;

namespace
{
    std::vector<std::vector<double>> draw(const ompl::base::SpaceInformationPtr &si, unsigned int seed, int count)
    {
        SeededSampler sampler(si, seed);
        ompl::base::State *s = si->allocState();
        std::vector<std::vector<double>> values;
        for (int i = 0; i < count; ++i)
        {
            sampler.sample(s);
            std::vector<double> v;
            si->getStateSpace()->copyToReals(v, s);
            values.push_back(v);
        }
        si->freeState(s);
        return values;
    }
} // namespace

TEST(SeededSampler, SameSeedSameSamplesWithinOneProcess)
{
    const auto si = test::planarWorld(5, 4, {});
    EXPECT_EQ(draw(si, 11, 50), draw(si, 11, 50));
    EXPECT_NE(draw(si, 11, 50), draw(si, 12, 50));
}

TEST(SeededSampler, RepeatsOnSE2)
{
    auto space = std::make_shared<ompl::base::SE2StateSpace>();
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(1);
    space->setBounds(bounds);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker([](const ompl::base::State *) { return true; });
    si->setup();
    EXPECT_TRUE(SeededSampler(si, 1).repeatable());
    const auto a = draw(si, 5, 30);
    EXPECT_EQ(a, draw(si, 5, 30));
    for (const auto &v : a)
        EXPECT_TRUE(v[0] >= 0 && v[0] <= 1 && v[1] >= 0 && v[1] <= 1 && v[2] >= -M_PI && v[2] <= M_PI);
}

TEST(SeededSampler, InformedSamplesLieInTheEllipse)
{
    const auto si = test::planarWorld(10, 10, {});
    const auto ends = test::polyline(si, {{3, 5}, {7, 5}});
    SeededSampler sampler(si, 2);
    ASSERT_TRUE(sampler.setInformed(ends.getState(0), ends.getState(1), 6.0));
    ompl::base::State *s = si->allocState();
    for (int i = 0; i < 500; ++i)
    {
        if (!sampler.sample(s))
            continue;
        EXPECT_LE(si->distance(ends.getState(0), s) + si->distance(s, ends.getState(1)), 6.0 + 1e-9);
    }
    si->freeState(s);
    EXPECT_FALSE(sampler.setInformed(ends.getState(0), ends.getState(1), 3.0));
}

namespace
{
    /// Fractions of \p count informed draws: accepted, and of those accepted
    /// the ones for which \p inside holds; every accepted draw must lie in the
    /// bounds and the ellipse with foci \p a, \p b and length \p length.
    std::pair<double, double> informedFractions(const ompl::base::SpaceInformationPtr &si,
                                                const std::pair<double, double> &a, const std::pair<double, double> &b,
                                                double length, int count,
                                                const std::function<bool(double, double)> &inside)
    {
        const auto ends = test::polyline(si, {a, b});
        SeededSampler sampler(si, 3);
        EXPECT_TRUE(sampler.setInformed(ends.getState(0), ends.getState(1), length));
        ompl::base::State *s = si->allocState();
        int accepted = 0;
        int in = 0;
        for (int i = 0; i < count; ++i)
        {
            if (!sampler.sample(s))
                continue;
            ++accepted;
            EXPECT_TRUE(si->satisfiesBounds(s));
            EXPECT_LE(si->distance(ends.getState(0), s) + si->distance(s, ends.getState(1)), length + 1e-9);
            const auto [x, y] = test::xy(s);
            in += inside(x, y);
        }
        si->freeState(s);
        return {static_cast<double>(accepted) / count, static_cast<double>(in) / std::max(accepted, 1)};
    }
} // namespace

TEST(SeededSampler, InformedSamplesAreUniformInAnEllipseInsideTheBounds)
{
    // Foci (3, 3) and (7, 7), length 8: semi-axes 4 along the diagonal and
    // sqrt(8) across it, inside the 10 x 10 bounds, so every draw is kept. Uniform:
    // half of them in the ellipse scaled by 1/sqrt(2), half on either side
    // of each axis.
    const auto si = test::planarWorld(10, 10, {});
    const double r = std::sqrt(0.5);
    auto scaled = [r](double x, double y) {
        const double along = ((x - 5) + (y - 5)) / std::sqrt(2.0);
        const double across = ((x - 5) - (y - 5)) / std::sqrt(2.0);
        return std::pow(along / (4 * r), 2) + std::pow(across / (std::sqrt(8.0) * r), 2) <= 1.0;
    };
    const auto [accepted, inScaled] = informedFractions(si, {3, 3}, {7, 7}, 8.0, 20000, scaled);
    EXPECT_EQ(accepted, 1.0);
    EXPECT_NEAR(inScaled, 0.5, 0.02);
    EXPECT_NEAR(informedFractions(si, {3, 3}, {7, 7}, 8.0, 20000, [](double x, double y) { return x + y > 10; }).second,
                0.5, 0.02);
    EXPECT_NEAR(informedFractions(si, {3, 3}, {7, 7}, 8.0, 20000, [](double x, double y) { return x > y; }).second, 0.5,
                0.02);
}

namespace
{
    /// The share of the 10 x 2 strip inside the ellipse with foci (2, 1) and
    /// (8, 1) and length \p length, counted on a fine grid.
    double stripShareInEllipse(double length)
    {
        int cells = 0;
        int inside = 0;
        for (int i = 0; i < 1000; ++i)
            for (int j = 0; j < 200; ++j)
            {
                const double x = (i + 0.5) / 100.0;
                const double y = (j + 0.5) / 100.0;
                ++cells;
                inside += std::hypot(x - 2, y - 1) + std::hypot(x - 8, y - 1) <= length;
            }
        return static_cast<double>(inside) / cells;
    }
} // namespace

TEST(SeededSampler, InformedSamplesAreUniformWhereTheBoundsCutTheEllipse)
{
    // A 10 x 2 strip and foci (2, 1), (8, 1) with length 8: the ellipse (area
    // 33) is larger than the strip (20), so the strip is drawn and the ellipse
    // rejects. The kept fraction is the area of their intersection over the
    // strip's.
    const auto si = test::planarWorld(10, 2, {});
    const auto [accepted, left] =
        informedFractions(si, {2, 1}, {8, 1}, 8.0, 20000, [](double x, double) { return x < 5; });
    EXPECT_NEAR(accepted, stripShareInEllipse(8.0), 0.01);
    EXPECT_NEAR(left, 0.5, 0.02);
}

TEST(SeededSampler, InformedSamplesAreTheUniformOnesWhenTheEllipseHoldsTheBounds)
{
    // The 10 x 2 strip's corners lie 10.298 from the foci (2, 1) and (8, 1)
    // together: at length 10.4 the ellipse holds the whole strip, every draw
    // is kept and the draws are the uniform sampler's.
    const auto si = test::planarWorld(10, 2, {});
    const auto ends = test::polyline(si, {{2, 1}, {8, 1}});
    SeededSampler informed(si, 4);
    ASSERT_TRUE(informed.setInformed(ends.getState(0), ends.getState(1), 10.4));
    SeededSampler uniform(si, 4);
    ompl::base::State *a = si->allocState();
    ompl::base::State *b = si->allocState();
    for (int i = 0; i < 2000; ++i)
    {
        ASSERT_TRUE(informed.sample(a));
        uniform.sample(b);
        ASSERT_TRUE(si->equalStates(a, b)) << "draw " << i;
    }
    si->freeState(a);
    si->freeState(b);
}

TEST(SeededSampler, InformedSamplesLeaveOutTheCornersTheEllipseMisses)
{
    // At length 10.2 the strip's corners stick out of the ellipse: the draws
    // there are rejected and every kept one lies in the ellipse.
    const auto si = test::planarWorld(10, 2, {});
    const double share = stripShareInEllipse(10.2);
    ASSERT_LT(share, 1.0);
    const auto [accepted, corner] =
        informedFractions(si, {2, 1}, {8, 1}, 10.2, 40000, [](double x, double y) { return x < 0.5 && y < 0.5; });
    EXPECT_LT(accepted, 1.0);
    EXPECT_NEAR(accepted, share, 0.005);
    EXPECT_GT(corner, 0.0);
}

TEST(SeededSampler, RegionMeasureIsTheSmallerOfTheEllipseAndTheBounds)
{
    const auto si = test::planarWorld(10, 10, {});
    const auto ends = test::polyline(si, {{3, 5}, {7, 5}});
    SeededSampler sampler(si, 1);
    EXPECT_DOUBLE_EQ(sampler.regionMeasure(), 100.0);
    // Length 5 between foci 4 apart: semi-axes 2.5 and 1.5.
    ASSERT_TRUE(sampler.setInformed(ends.getState(0), ends.getState(1), 5.0));
    EXPECT_NEAR(sampler.regionMeasure(), M_PI * 2.5 * 1.5, 1e-9);
    ASSERT_TRUE(sampler.setInformed(ends.getState(0), ends.getState(1), 40.0));
    EXPECT_DOUBLE_EQ(sampler.regionMeasure(), 100.0);
}

TEST(SeededSampler, NearSamplesInRnAreNormalWithTheDeviationAsked)
{
    const auto si = test::planarWorld(10, 10, {});
    const auto centre = test::polyline(si, {{5, 5}});
    SeededSampler sampler(si, 4);
    ompl::base::State *s = si->allocState();
    const int count = 20000;
    double sum[2] = {0, 0};
    double squares[2] = {0, 0};
    for (int i = 0; i < count; ++i)
    {
        EXPECT_TRUE(sampler.sampleNear(centre.getState(0), 0.5, s));
        const auto [x, y] = test::xy(s);
        sum[0] += x - 5;
        sum[1] += y - 5;
        squares[0] += (x - 5) * (x - 5);
        squares[1] += (y - 5) * (y - 5);
    }
    si->freeState(s);
    for (int axis = 0; axis < 2; ++axis)
    {
        EXPECT_NEAR(sum[axis] / count, 0.0, 0.02);
        EXPECT_NEAR(std::sqrt(squares[axis] / count), 0.5, 0.02);
    }
}

TEST(SeededSampler, NearSamplesInSE2StepAsFarAsANormalDeviation)
{
    auto space = std::make_shared<ompl::base::SE2StateSpace>();
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(10);
    space->setBounds(bounds);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker([](const ompl::base::State *) { return true; });
    si->setup();
    ompl::base::ScopedState<ompl::base::SE2StateSpace> centre(space);
    centre->setXY(5, 5);
    centre->setYaw(0);
    SeededSampler sampler(si, 6);
    ompl::base::State *s = si->allocState();
    const int count = 20000;
    double total = 0;
    for (int i = 0; i < count; ++i)
    {
        EXPECT_TRUE(sampler.sampleNear(centre.get(), 0.05, s));
        total += si->distance(centre.get(), s);
    }
    si->freeState(s);
    // The mean of |N(0, 0.05)|: 0.05 sqrt(2 / pi).
    EXPECT_NEAR(total / count, 0.05 * std::sqrt(2.0 / M_PI), 0.002);
}
