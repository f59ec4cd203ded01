#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <chrono>

namespace ctopprm
{
    /// Whether \p ptc has fired, asked every so many calls. Asking costs a
    /// clock read or more (30 ns on the project's machine, a fifth of a bridge
    /// test), so a loop of cheap steps asks every few dozen microseconds: the
    /// number of calls between questions doubles, up to \p longestPeriod,
    /// while they come sooner than that, and shrinks at once in proportion
    /// when they come later, so after a slow step (a user's expensive
    /// checker) the next question comes at most \p longestPeriod calls on.
    class PeriodicCheck
    {
    public:
        PeriodicCheck(const ompl::base::PlannerTerminationCondition &ptc, unsigned int longestPeriod)
            : ptc_(ptc), longestPeriod_(longestPeriod), lastAsked_(Clock::now())
        {}
        bool fired()
        {
            if (fired_ || ++calls_ < period_)
                return fired_;
            calls_ = 0;
            const auto now = Clock::now();
            const auto since = now - lastAsked_;
            lastAsked_ = now;
            if (since < soonest)
                period_ = std::min(2 * period_, longestPeriod_);
            else if (since > latest)
                period_ = std::max(1u, static_cast<unsigned int>(period_ * soonest.count() / since.count()));
            fired_ = ptc_;
            return fired_;
        }

    private:
        using Clock = std::chrono::steady_clock;
        static constexpr Clock::duration soonest = std::chrono::microseconds(10);
        static constexpr Clock::duration latest = std::chrono::microseconds(40);

        const ompl::base::PlannerTerminationCondition &ptc_;
        unsigned int longestPeriod_;
        Clock::time_point lastAsked_;
        unsigned int period_{1};
        unsigned int calls_{0};
        bool fired_{false};
    };
} // namespace ctopprm
