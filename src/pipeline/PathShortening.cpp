#include "pipeline/PathShortening.h"

#include "pipeline/CheckCounts.h"
#include "pipeline/PathSampling.h"
#include "pipeline/PeriodicCheck.h"

#include <algorithm>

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
                    // Reaching only a repeated vertex of the path moves the
                    // anchor but adds no zero-length motion.
                    dense.state(reach, next);
                    if (si->distance(anchorState, next) > 0)
                        result.append(next);
                    std::swap(anchorState, next);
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

    ompl::geometric::PathGeometric pullForward(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                               const ompl::base::PlannerTerminationCondition &ptc)
    {
        return pull(path, uvdResolution, ptc);
    }

    ompl::geometric::PathGeometric cutCorners(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                              const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto &si = path.getSpaceInformation();
        const std::size_t n = path.getStateCount();
        if (n < 3)
            return path;
        const auto &space = si->getStateSpace();
        ompl::geometric::PathGeometric result(si);
        result.append(path.getState(0));
        ompl::base::State *a = si->allocState();
        ompl::base::State *b = si->allocState();
        ompl::base::State *freeA = si->allocState();
        ompl::base::State *freeB = si->allocState();
        PeriodicCheck stop(ptc, 16);
        for (std::size_t i = 1; i + 1 < n && !stop.fired(); ++i)
        {
            // The corner's first neighbour is the last state kept: the last
            // chord's far end once a corner is cut.
            const ompl::base::State *previous = result.getState(static_cast<unsigned int>(result.getStateCount() - 1));
            const ompl::base::State *corner = path.getState(i);
            const ompl::base::State *next = path.getState(i + 1);
            // A vertex within Delta d of the last one kept splits a corner in
            // two, each with a segment too short to cut along: it is dropped
            // when the motion past it is free (a triangle narrower than
            // Delta d, which the sweeps ignore anyway).
            if (si->distance(previous, corner) < uvdResolution && countedCheckMotion(*si, previous, next))
                continue;
            const double longer = std::max(si->distance(previous, corner), si->distance(corner, next));
            const double step = longer > uvdResolution ? uvdResolution / longer : 1.0;
            // The chord's ends stop at the segments' midpoints: a corner cut
            // further would leave the next one a segment too short to cut
            // along (removing a corner outright is the pull's work).
            double cut = 0;
            while (cut + step <= 0.5 && !stop.fired())
            {
                space->interpolate(corner, previous, cut + step, a);
                space->interpolate(corner, next, cut + step, b);
                if (!countedCheckMotion(*si, a, b))
                    break;
                std::swap(a, freeA);
                std::swap(b, freeB);
                cut += step;
            }
            // The cut's own ends were never motion checks: a discrete
            // validator checks other points of a piece of a checked motion.
            if (cut > 0 && countedCheckMotion(*si, previous, freeA) && countedCheckMotion(*si, freeB, next))
            {
                result.append(freeA);
                result.append(freeB);
            }
            else
                result.append(corner);
        }
        result.append(path.getState(n - 1));
        for (auto *state : {a, b, freeA, freeB})
            si->freeState(state);
        return stop.fired() ? path : result;
    }

    ompl::geometric::PathGeometric tightenPath(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                               const ompl::base::PlannerTerminationCondition &ptc)
    {
        // The pull's own vertices lie on the path it was given, in free
        // space where a tangent to an obstacle left it: cut them too.
        return cutCorners(shortenPath(cutCorners(path, uvdResolution, ptc), uvdResolution, ptc), uvdResolution, ptc);
    }
} // namespace ctopprm
