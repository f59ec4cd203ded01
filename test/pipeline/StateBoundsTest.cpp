#include "pipeline/StateBounds.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <limits>

using namespace ctopprm;
namespace ob = ompl::base;

namespace
{
    /// R^n whose states must also keep their first coordinate non-negative:
    /// a subclass whose bounds are its own.
    class RightHalfSpace : public ob::RealVectorStateSpace
    {
    public:
        using ob::RealVectorStateSpace::RealVectorStateSpace;
        bool satisfiesBounds(const ob::State *state) const override
        {
            return state->as<StateType>()->values[0] >= 0.0 && ob::RealVectorStateSpace::satisfiesBounds(state);
        }
    };

    ob::SpaceInformationPtr spaceInformation(const std::shared_ptr<ob::RealVectorStateSpace> &space, double low,
                                             double high)
    {
        ob::RealVectorBounds bounds(space->getDimension());
        bounds.setLow(low);
        bounds.setHigh(high);
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }
} // namespace

TEST(StateBounds, AnswersAsTheRealVectorSpaceDoesAtItsTolerance)
{
    const double eps = std::numeric_limits<double>::epsilon();
    for (const unsigned int dimension : {1u, 2u, 3u, 6u})
    {
        const auto si = spaceInformation(std::make_shared<ob::RealVectorStateSpace>(dimension), -1.0, 2.0);
        const auto *bounds = plainRealVectorBounds(*si);
        ASSERT_NE(bounds, nullptr);
        ompl::RNG rng(3);
        ob::ScopedState<> state(si);
        int outside = 0;
        for (int k = 0; k < 4000; ++k)
        {
            for (unsigned int i = 0; i < dimension; ++i)
            {
                // Inside, on a bound, just past it by less, as much as and
                // more than the tolerance, and far outside.
                const double bound = rng.uniformBool() ? -1.0 : 2.0;
                const double past = bound < 0.0 ? -1.0 : 1.0;
                const int kind = rng.uniformInt(0, 5);
                state[i] = kind == 0   ? rng.uniformReal(-1.0, 2.0)
                           : kind == 5 ? bound + past * rng.uniformReal(0.1, 10.0)
                                       : bound + past * eps * 0.75 * (kind - 1);
            }
            const bool expected = si->satisfiesBounds(state.get());
            outside += !expected;
            ASSERT_EQ(satisfiesBounds(*si, bounds, state.get()), expected) << "state " << k;
        }
        EXPECT_GT(outside, 100);
    }
}

TEST(StateBounds, SeesBoundsSetAfterwards)
{
    const auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    const auto si = spaceInformation(space, 0.0, 1.0);
    const auto *bounds = plainRealVectorBounds(*si);
    ob::ScopedState<> state(si);
    state = std::vector<double>{1.5, 0.5};
    EXPECT_FALSE(satisfiesBounds(*si, bounds, state.get()));
    ob::RealVectorBounds wider(2);
    wider.setLow(0.0);
    wider.setHigh(2.0);
    space->setBounds(wider);
    EXPECT_TRUE(satisfiesBounds(*si, bounds, state.get()));
}

TEST(StateBounds, AsksASubclassOrAnyOtherSpaceForItsOwnBounds)
{
    const auto half = spaceInformation(std::make_shared<RightHalfSpace>(2), -1.0, 1.0);
    EXPECT_EQ(plainRealVectorBounds(*half), nullptr);
    ob::ScopedState<> state(half);
    state = std::vector<double>{-0.5, 0.0};
    EXPECT_FALSE(satisfiesBounds(*half, plainRealVectorBounds(*half), state.get()));
    state = std::vector<double>{0.5, 0.0};
    EXPECT_TRUE(satisfiesBounds(*half, plainRealVectorBounds(*half), state.get()));

    auto se2 = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(1.0);
    se2->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(se2);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    EXPECT_EQ(plainRealVectorBounds(*si), nullptr);
    ob::ScopedState<ob::SE2StateSpace> pose(si);
    pose->setXY(0.5, 0.5);
    pose->setYaw(0.0);
    EXPECT_TRUE(satisfiesBounds(*si, nullptr, pose.get()));
    pose->setXY(1.5, 0.5);
    EXPECT_FALSE(satisfiesBounds(*si, nullptr, pose.get()));
}
