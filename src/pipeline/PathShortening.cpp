#include "pipeline/PathShortening.h"

#include "pipeline/CheckCounts.h"

#include "pipeline/PathSampling.h"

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
            const auto dense = densify(path, uvdResolution, ptc);
            if (ptc)
                return path;
            const std::size_t m = dense.getStateCount();
            ompl::geometric::PathGeometric result(si);
            if (m == 0)
                return result;
            auto at = [&dense](std::size_t i) { return dense.getState(static_cast<unsigned int>(i)); };
            std::size_t anchor = 0;
            result.append(at(0));
            while (anchor + 1 < m)
            {
                std::size_t reach = anchor;
                while (reach + 1 < m && !ptc && countedCheckMotion(*si, at(anchor), at(reach + 1)))
                    ++reach;
                // The dense points past the anchor were never checked: an
                // interrupted pass keeps the path it was given.
                if (ptc)
                    return path;
                // Nothing reachable happens only where a discrete motion
                // validator passed a motion that it rejects piecewise; the
                // pass then keeps the path it was given.
                if (reach == anchor)
                    return path;
                result.append(at(reach));
                anchor = reach;
            }
            return result;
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
