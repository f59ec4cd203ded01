#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

namespace ctopprm
{
    /// Whether \p ptc has fired, asked every \p period calls (a loop of
    /// cheap steps would spend more on the question than on the work).
    class PeriodicCheck
    {
    public:
        PeriodicCheck(const ompl::base::PlannerTerminationCondition &ptc, unsigned int period)
            : ptc_(ptc), period_(period)
        {}
        bool fired()
        {
            if (++calls_ % period_ == 0)
                fired_ = fired_ || ptc_;
            return fired_;
        }

    private:
        const ompl::base::PlannerTerminationCondition &ptc_;
        unsigned int period_;
        unsigned int calls_{0};
        bool fired_{false};
    };
} // namespace ctopprm
