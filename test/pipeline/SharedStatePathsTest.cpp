#include "pipeline/SharedStatePaths.h"

#include "TestWorlds.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace ctopprm;

TEST(SharedStatePaths, GivesTheStatesItHeldBackToThePool)
{
    const auto si = test::planarWorld(5, 4, {});
    StatePool pool(si);
    const auto path = test::polyline(si, {{0.5, 0.5}, {1.0, 2.0}});
    const ompl::base::State *held = nullptr;
    {
        SharedStatePaths shared(pool);
        held = shared.hold(path.getState(1));
        EXPECT_NE(held, path.getState(1));
        EXPECT_EQ(test::xy(held), test::xy(path.getState(1)));
    }
    // The only state the pool has is the one held.
    ompl::base::State *taken = pool.take();
    EXPECT_EQ(taken, held);
    pool.give(taken);
}

TEST(SharedStatePaths, ViewsReadThePathsStatesAndFreeNone)
{
    const auto si = test::planarWorld(5, 4, {});
    StatePool pool(si);
    const auto path = test::polyline(si, {{0.5, 0.5}, {1.0, 2.0}, {3.0, 2.5}});
    {
        SharedStatePaths shared(pool);
        shared.paths().reserve(2);
        shared.addView(path);
        shared.addView(path);
        ASSERT_EQ(shared.paths().size(), 2u);
        for (const auto &view : shared.paths())
        {
            ASSERT_EQ(view.getStateCount(), path.getStateCount());
            for (unsigned int i = 0; i < path.getStateCount(); ++i)
                EXPECT_EQ(view.getState(i), path.getState(i));
        }
        // A copy owns its states.
        const ompl::geometric::PathGeometric copy = shared.paths().front();
        EXPECT_NE(copy.getState(0), path.getState(0));
        EXPECT_DOUBLE_EQ(copy.length(), path.length());
    }
    // Under AddressSanitizer a view that freed the path's states would make this a use after free.
    EXPECT_EQ(test::xy(path.getState(2)), std::make_pair(3.0, 2.5));
}

TEST(SharedStatePaths, RefusesAViewBeyondTheRoomReserved)
{
    const auto si = test::planarWorld(5, 4, {});
    StatePool pool(si);
    const auto path = test::polyline(si, {{0.5, 0.5}, {1.0, 2.0}});
    SharedStatePaths shared(pool);
    shared.paths().reserve(1);
    while (shared.paths().size() < shared.paths().capacity())
        shared.addView(path);
    EXPECT_THROW(shared.addView(path), std::invalid_argument);
    EXPECT_EQ(shared.paths().size(), shared.paths().capacity());
}
