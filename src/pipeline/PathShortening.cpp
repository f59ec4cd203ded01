#include "pipeline/PathShortening.h"

#include "pipeline/CheckCounts.h"

#include "pipeline/PathSampling.h"
#include "pipeline/PeriodicCheck.h"

namespace ctopprm
{
    namespace
    {
        /// One greedy pass from the path's first state to its last. A point
        /// becomes an anchor only as the end of a motion that passed
        /// checkMotion, which checks the end state too, so the dense points
        /// need no validity check of their own.
        ompl::geometric::PathGeometric pull(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                            const ompl::base::PlannerTerminationCondition &ptc)
        {
            const auto &si = path.getSpaceInformation();
            const DensePoints dense(path, uvdResolution);
            const std::size_t m = dense.size();
            ompl::geometric::PathGeometric result(si);
            if (m == 0)
                return result;
            ompl::base::State *anchorState = si->allocState();
            ompl::base::State *next = si->allocState();
            std::size_t anchor = 0;
            dense.state(0, anchorState);
            result.append(anchorState);
            // A motion check can be as cheap as the question to ptc.
            PeriodicCheck stop(ptc, 16);
            bool complete = true;
            while (complete && anchor + 1 < m)
            {
                std::size_t reach = anchor;
                while (reach + 1 < m && !stop.fired())
                {
                    dense.state(reach + 1, next);
                    if (!countedCheckMotion(*si, anchorState, next))
                        break;
                    ++reach;
                }
                // The dense points past the anchor were never checked: an
                // interrupted pass keeps the path it was given. Nothing
                // reachable happens only where a discrete motion validator
                // passed a motion that it rejects piecewise; the pass then
                // keeps the path it was given too.
                complete = !stop.fired() && reach > anchor;
                if (complete)
                {
                    dense.state(reach, anchorState);
                    result.append(anchorState);
                    anchor = reach;
                }
            }
            si->freeState(anchorState);
            si->freeState(next);
            return complete ? result : path;
        }
    } // namespace

    ompl::geometric::PathGeometric shortenPath(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                               const ompl::base::PlannerTerminationCondition &ptc)
    {
        auto backward = path;
        backward.reverse();
        auto shortened = pull(backward, uvdResolution, ptc);
        shortened.reverse();
        return pull(shortened, uvdResolution, ptc);
    }
} // namespace ctopprm
