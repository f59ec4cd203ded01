#include "pipeline/PeriodicCheck.h"

#include <gtest/gtest.h>

#include <chrono>

using ctopprm::PeriodicCheck;

namespace
{
    /// A step of \p duration, spent on the clock rather than asleep so the
    /// scheduler cannot stretch it much.
    void busyFor(std::chrono::microseconds duration)
    {
        const auto until = std::chrono::steady_clock::now() + duration;
        while (std::chrono::steady_clock::now() < until)
        {}
    }
} // namespace

TEST(PeriodicCheck, AsksAtItsLongestPeriodFirstAndNeverAgainOnceFired)
{
    int asked = 0;
    const ompl::base::PlannerTerminationCondition ptc([&] { return ++asked > 0; });
    PeriodicCheck stop(ptc, 32);
    for (int i = 1; i < 32; ++i)
        EXPECT_FALSE(stop.fired());
    EXPECT_TRUE(stop.fired());
    EXPECT_TRUE(stop.fired());
    EXPECT_EQ(asked, 1);
}

TEST(PeriodicCheck, AsksRarelyBetweenCheapSteps)
{
    int asked = 0;
    const ompl::base::PlannerTerminationCondition ptc([&] { return ++asked < 0; });
    PeriodicCheck stop(ptc, 64);
    const int calls = 1000000;
    for (int i = 0; i < calls; ++i)
        ASSERT_FALSE(stop.fired());
    // Never more than 64 calls apart, and only as often as that when a call
    // takes next to nothing.
    EXPECT_GE(asked, calls / 64);
    EXPECT_LT(asked, calls / 32);
}

TEST(PeriodicCheck, AsksWithinItsLongestPeriodOfASlowStepAndThenAfterEachOne)
{
    int asked = 0;
    const ompl::base::PlannerTerminationCondition ptc([&] { return ++asked < 0; });
    const unsigned int longest = 16;
    PeriodicCheck stop(ptc, longest);
    for (int i = 0; i < 100000; ++i)
        stop.fired();
    const int cheap = asked;
    unsigned int slow = 0;
    while (asked == cheap)
    {
        busyFor(std::chrono::microseconds(100));
        stop.fired();
        ++slow;
    }
    EXPECT_LE(slow, longest);
    const int before = asked;
    for (int i = 0; i < 10; ++i)
    {
        busyFor(std::chrono::microseconds(100));
        stop.fired();
    }
    EXPECT_EQ(asked - before, 10);
}
