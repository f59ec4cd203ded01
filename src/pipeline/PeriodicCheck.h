#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <chrono>

namespace ctopprm
{
    /// Whether \p ptc has fired, asked every so many calls. Asking costs a
    /// clock read or more (30 ns on the project's machine, a fifth of a bridge
    /// test), so a loop of cheap steps asks every \p longestPeriod calls, as
    /// long as the questions come within 40 us of each other. When they come
    /// later (a user's expensive checker), the period shrinks in proportion
    /// at once, down to every call, and doubles back while they come within
    /// 10 us: after a slow step the next question comes at most \p
    /// longestPeriod calls on, and then after each slow step.
    class PeriodicCheck
    {
    public:
        PeriodicCheck(const ompl::base::PlannerTerminationCondition &ptc, unsigned int longestPeriod)
            : ptc_(ptc), longestPeriod_(longestPeriod), period_(longestPeriod)
        {}
        bool fired()
        {
            if (fired_ || ++calls_ < period_)
                return fired_;
            calls_ = 0;
            const auto now = Clock::now();
            if (asked_)
            {
                const auto since = now - lastAsked_;
                if (since < soonest)
                    period_ = std::min(2 * period_, longestPeriod_);
                else if (since > latest)
                    period_ = std::max(1u, static_cast<unsigned int>(period_ * soonest.count() / since.count()));
            }
            asked_ = true;
            lastAsked_ = now;
            fired_ = ptc_;
            return fired_;
        }

    private:
        using Clock = std::chrono::steady_clock;
        static constexpr Clock::duration soonest = std::chrono::microseconds(10);
        static constexpr Clock::duration latest = std::chrono::microseconds(40);

        const ompl::base::PlannerTerminationCondition &ptc_;
        unsigned int longestPeriod_;
        unsigned int period_;
        unsigned int calls_{0};
        Clock::time_point lastAsked_;
        bool asked_{false};
        bool fired_{false};
    };
} // namespace ctopprm
