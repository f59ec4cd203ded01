#include "pipeline/StatePool.h"

#include "TestWorlds.h"

#include <gtest/gtest.h>

#include <stdexcept>

using ctopprm::PooledState;
using ctopprm::StatePool;

TEST(StatePool, HandsBackTheStatesItWasGiven)
{
    const auto si = ctopprm::test::planarWorld(5, 4, {});
    StatePool pool(si);
    auto *first = pool.take();
    pool.give(first);
    EXPECT_EQ(pool.take(), first);
    auto *second = pool.take();
    EXPECT_NE(second, first);
    pool.give(first);
    pool.give(second);
}

TEST(StatePool, CopiesAndAppendsStatesOfEqualValue)
{
    const auto si = ctopprm::test::planarWorld(5, 4, {});
    StatePool pool(si);
    auto path = ctopprm::test::polyline(si, {{0.5, 0.5}, {4.5, 3.5}});
    ompl::geometric::PathGeometric copy(si);
    pool.assign(copy, path);
    ASSERT_EQ(copy.getStateCount(), 2u);
    for (unsigned int i = 0; i < 2; ++i)
    {
        EXPECT_TRUE(si->equalStates(copy.getState(i), path.getState(i)));
        EXPECT_NE(copy.getState(i), path.getState(i));
    }
    pool.append(copy, path.getState(0));
    ASSERT_EQ(copy.getStateCount(), 3u);
    EXPECT_TRUE(si->equalStates(copy.getState(2), path.getState(0)));
    pool.assign(copy, copy);
    EXPECT_EQ(copy.getStateCount(), 3u);
}

TEST(StatePool, TakesAPathsStatesAndLeavesItEmpty)
{
    const auto si = ctopprm::test::planarWorld(5, 4, {});
    StatePool pool(si);
    auto path = ctopprm::test::polyline(si, {{0.5, 0.5}, {4.5, 3.5}});
    const auto *last = path.getState(1);
    pool.give(path);
    EXPECT_EQ(path.getStateCount(), 0u);
    auto *taken = pool.take();
    EXPECT_EQ(taken, last);
    pool.give(taken);
}

TEST(StatePool, ScopedStateGoesBackWhenItsScopeEnds)
{
    const auto si = ctopprm::test::planarWorld(5, 4, {});
    StatePool pool(si);
    const ompl::base::State *scratch = nullptr;
    {
        const PooledState state(pool);
        scratch = state.get();
    }
    auto *again = pool.take();
    EXPECT_EQ(again, scratch);
    pool.give(again);
}

TEST(StatePool, RefusesAPathOfAnotherSpace)
{
    const auto si = ctopprm::test::planarWorld(5, 4, {});
    const auto other = ctopprm::test::planarWorld(5, 4, {});
    StatePool pool(si);
    auto path = ctopprm::test::polyline(other, {{0.5, 0.5}, {4.5, 3.5}});
    EXPECT_THROW(pool.give(path), std::invalid_argument);
    EXPECT_EQ(path.getStateCount(), 2u);
    StatePool empty(nullptr);
    EXPECT_THROW(empty.take(), std::invalid_argument);
}
