#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <chrono>

namespace ctopprm
{
    /// Whether \p ptc has fired, asked every so many calls. Asking costs a
    /// clock read or more (30 ns on the project's machine, a fifth of a bridge
    /// test), so a loop of cheap steps asks every few dozen microseconds: the
    /// number of calls between questions doubles while they come sooner than
    /// that and halves while they come later, so a slow step (a user's
    /// expensive checker) is followed by a question at once.
    class PeriodicCheck
    {
    public:
        explicit PeriodicCheck(const ompl::base::PlannerTerminationCondition &ptc) : ptc_(ptc), lastAsked_(Clock::now())
        {}
        bool fired()
        {
            if (fired_ || ++calls_ < period_)
                return fired_;
            calls_ = 0;
            const auto now = Clock::now();
            const auto since = now - lastAsked_;
            lastAsked_ = now;
            if (since < soonest && period_ < longestPeriod)
                period_ *= 2;
            else if (since > latest && period_ > 1)
                period_ /= 2;
            fired_ = ptc_;
            return fired_;
        }

    private:
        using Clock = std::chrono::steady_clock;
        static constexpr auto soonest = std::chrono::microseconds(10);
        static constexpr auto latest = std::chrono::microseconds(40);
        static constexpr unsigned int longestPeriod = 1024;

        const ompl::base::PlannerTerminationCondition &ptc_;
        Clock::time_point lastAsked_;
        unsigned int period_{1};
        unsigned int calls_{0};
        bool fired_{false};
    };
} // namespace ctopprm
