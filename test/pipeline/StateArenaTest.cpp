#include "pipeline/StateArena.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <gtest/gtest.h>

#include <vector>

using ctopprm::StateArena;
namespace ob = ompl::base;

namespace
{
    ob::SpaceInformationPtr spaceInformation(const ob::StateSpacePtr &space)
    {
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    ob::SpaceInformationPtr plane()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(3);
        space->setBounds(-10.0, 10.0);
        return spaceInformation(space);
    }
} // namespace

TEST(StateArena, CopiesStayEqualToTheirSourcesWhileMoreAreMade)
{
    const auto si = plane();
    StateArena arena(si);
    arena.reserve(10);
    ob::ScopedState<> source(si);
    std::vector<std::vector<double>> values;
    std::vector<const ob::State *> copies;
    // Past the reserved block and through several more.
    for (int i = 0; i < 1000; ++i)
    {
        source.random();
        values.push_back(source.reals());
        copies.push_back(arena.copy(source.get()));
        ASSERT_TRUE(si->equalStates(copies.back(), source.get()));
    }
    for (std::size_t i = 0; i < copies.size(); ++i)
    {
        const double *x = copies[i]->as<ob::RealVectorStateSpace::StateType>()->values;
        ASSERT_EQ(std::vector<double>(x, x + 3), values[i]) << "copy " << i;
    }
}

TEST(StateArena, CopiesOtherSpacesStatesWithTheSpace)
{
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-1.0);
    bounds.setHigh(1.0);
    space->setBounds(bounds);
    const auto si = spaceInformation(space);
    StateArena arena(si);
    arena.reserve(4);
    ob::ScopedState<ob::SE2StateSpace> pose(si);
    for (int i = 0; i < 20; ++i)
    {
        pose.random();
        const ob::State *copy = arena.copy(pose.get());
        EXPECT_NE(copy, pose.get());
        EXPECT_TRUE(si->equalStates(copy, pose.get()));
    }
}
