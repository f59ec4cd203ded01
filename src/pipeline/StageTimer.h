#pragma once

#include <ctopprm/PlannerStatistics.h>

#include "pipeline/CheckCounts.h"

#include <ompl/util/Time.h>

namespace ctopprm
{
    /// Adds the milliseconds of its own lifetime, and the state, motion and
    /// hull checks made on this thread meanwhile, to one stage's statistics, so a
    /// stage is measured by the scope that runs it, whatever way it leaves.
    class StageTimer
    {
    public:
        StageTimer(PlannerStatistics &statistics, StageStatistics stage)
            : statistics_(statistics), stage_(stage), began_(ompl::time::now()), checks_(threadCheckCounts())
        {}
        ~StageTimer()
        {
            const CheckCounts &now = threadCheckCounts();
            statistics_.add(stage_.ms, 1000.0 * ompl::time::seconds(ompl::time::now() - began_));
            statistics_.add(stage_.stateChecks, static_cast<double>(now.states - checks_.states));
            statistics_.add(stage_.motionChecks, static_cast<double>(now.motions - checks_.motions));
            statistics_.add(stage_.hullChecks, static_cast<double>(now.hulls - checks_.hulls));
        }
        StageTimer(const StageTimer &) = delete;
        StageTimer &operator=(const StageTimer &) = delete;

    private:
        PlannerStatistics &statistics_;
        StageStatistics stage_;
        ompl::time::point began_;
        CheckCounts checks_;
    };
} // namespace ctopprm
