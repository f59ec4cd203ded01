#include "pipeline/StateDistance.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

using namespace ctopprm;
namespace ob = ompl::base;

namespace
{
    /// R^n measured along its first axis only: a subclass whose distance is its own.
    class FirstAxisSpace : public ob::RealVectorStateSpace
    {
    public:
        using ob::RealVectorStateSpace::RealVectorStateSpace;
        double distance(const ob::State *a, const ob::State *b) const override
        {
            return std::abs(a->as<StateType>()->values[0] - b->as<StateType>()->values[0]);
        }
    };

    ob::SpaceInformationPtr spaceInformation(const std::shared_ptr<ob::StateSpace> &space)
    {
        ob::RealVectorBounds bounds(space->getDimension());
        bounds.setLow(-100.0);
        bounds.setHigh(100.0);
        if (auto *rn = dynamic_cast<ob::RealVectorStateSpace *>(space.get()))
            rn->setBounds(bounds);
        else
        {
            bounds.resize(2);
            space->as<ob::SE2StateSpace>()->setBounds(bounds);
        }
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    /// An SE(2) state of \p si at (\p x, \p y) with yaw \p yaw.
    ob::ScopedState<ob::SE2StateSpace> se2State(const ob::SpaceInformationPtr &si, double x, double y, double yaw)
    {
        ob::ScopedState<ob::SE2StateSpace> state(si);
        state->setXY(x, y);
        state->setYaw(yaw);
        return state;
    }

    /// Expects StateDistance to give si->distance() to the bit for random pairs of states.
    void expectTheSpacesDistance(const ob::SpaceInformationPtr &si)
    {
        ompl::RNG rng(7);
        const StateDistance distance(*si);
        ob::ScopedState<> a(si);
        ob::ScopedState<> b(si);
        for (int k = 0; k < 1000; ++k)
        {
            for (unsigned int i = 0; i < si->getStateDimension(); ++i)
            {
                // Coordinates of every magnitude, so that the order of the sum shows.
                a[i] = rng.uniformReal(-1.0, 1.0) * std::pow(10.0, rng.uniformInt(-8, 2));
                b[i] = rng.uniformReal(-1.0, 1.0) * std::pow(10.0, rng.uniformInt(-8, 2));
            }
            ASSERT_EQ(distance(a.get(), b.get()), si->distance(a.get(), b.get())) << "pair " << k;
        }
    }
} // namespace

TEST(StateDistance, GivesTheRealVectorSpacesDistanceToTheBit)
{
    for (const unsigned int dimension : {1u, 2u, 3u, 7u})
        expectTheSpacesDistance(spaceInformation(std::make_shared<ob::RealVectorStateSpace>(dimension)));
}

TEST(StateDistance, AsksASubclassOrAnyOtherSpaceForItsOwnDistance)
{
    const auto firstAxis = spaceInformation(std::make_shared<FirstAxisSpace>(3));
    expectTheSpacesDistance(firstAxis);
    ob::ScopedState<> a(firstAxis);
    ob::ScopedState<> b(firstAxis);
    a = std::vector<double>{1.0, 0.0, 0.0};
    b = std::vector<double>{4.0, 4.0, 0.0};
    EXPECT_EQ(StateDistance(*firstAxis)(a.get(), b.get()), 3.0);

    const auto se2 = spaceInformation(std::make_shared<ob::SE2StateSpace>());
    const StateDistance distance(*se2);
    const auto p = se2State(se2, 0.0, 0.0, 3.0);
    const auto q = se2State(se2, 3.0, 4.0, -3.0);
    EXPECT_EQ(distance(p.get(), q.get()), se2->distance(p.get(), q.get()));
    EXPECT_GT(distance(p.get(), q.get()), 5.0);
}

TEST(StateEquality, AnswersAsTheRealVectorSpaceDoesAtItsTolerance)
{
    const auto si = spaceInformation(std::make_shared<ob::RealVectorStateSpace>(3));
    const StateEquality equal(*si);
    ompl::RNG rng(11);
    ob::ScopedState<> a(si);
    ob::ScopedState<> b(si);
    for (int k = 0; k < 2000; ++k)
    {
        for (unsigned int i = 0; i < 3; ++i)
        {
            a[i] = rng.uniformReal(-1.0, 1.0);
            // Offsets below, at and above the space's tolerance, and none.
            const double offset = std::numeric_limits<double>::epsilon() * rng.uniformInt(0, 4) * 0.75;
            b[i] = rng.uniformInt(0, 3) == 0 ? a[i] : a[i] + (rng.uniformBool() ? offset : -offset);
        }
        ASSERT_EQ(equal(a.get(), b.get()), si->getStateSpace()->equalStates(a.get(), b.get())) << "pair " << k;
    }
    EXPECT_TRUE(equal(a.get(), a.get()));
}

TEST(StateEquality, AsksAnyOtherSpace)
{
    const auto se2 = spaceInformation(std::make_shared<ob::SE2StateSpace>());
    const StateEquality equal(*se2);
    const auto p = se2State(se2, 1.0, 2.0, 0.5);
    EXPECT_TRUE(equal(p.get(), se2State(se2, 1.0, 2.0, 0.5).get()));
    EXPECT_FALSE(equal(p.get(), se2State(se2, 1.0, 2.0, 0.6).get()));
}

TEST(PathLength, IsThePathsOwnLengthToTheBit)
{
    ompl::RNG rng(5);
    for (const auto &si : {spaceInformation(std::make_shared<ob::RealVectorStateSpace>(2)),
                           spaceInformation(std::make_shared<ob::RealVectorStateSpace>(3)),
                           spaceInformation(std::make_shared<ob::SE2StateSpace>())})
    {
        ompl::geometric::PathGeometric path(si);
        EXPECT_EQ(pathLength(path), 0.0);
        ob::ScopedState<> state(si);
        for (int k = 0; k < 50; ++k)
        {
            state.random();
            path.append(state.get());
            ASSERT_EQ(pathLength(path), path.length()) << "states " << k + 1;
        }
    }
}
