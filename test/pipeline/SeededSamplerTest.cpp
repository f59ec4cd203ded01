#include "pipeline/SeededSampler.h"

#include "TestWorlds.h"

#include <ompl/base/spaces/SE2StateSpace.h>

#include <gtest/gtest.h>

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
