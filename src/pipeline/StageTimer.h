#pragma once

#include <ctopprm/PlannerStatistics.h>

#include <ompl/util/Time.h>

namespace ctopprm
{
    /// Adds the milliseconds of its own lifetime to one statistic of a solve,
    /// so a stage is timed by the scope that runs it, whatever way it leaves.
    class StageTimer
    {
    public:
        StageTimer(PlannerStatistics &statistics, Statistic time)
            : statistics_(statistics), time_(time), began_(ompl::time::now())
        {}
        ~StageTimer() { statistics_.add(time_, 1000.0 * ompl::time::seconds(ompl::time::now() - began_)); }
        StageTimer(const StageTimer &) = delete;
        StageTimer &operator=(const StageTimer &) = delete;

    private:
        PlannerStatistics &statistics_;
        Statistic time_;
        ompl::time::point began_;
    };
} // namespace ctopprm
