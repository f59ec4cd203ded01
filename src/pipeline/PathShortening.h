#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

namespace ctopprm
{
    /// Shortens a path while keeping it in its class: a backward then a
    /// forward pass over the path densified at \p uvdResolution; each pass keeps
    /// an anchor and moves on while the straight motion from the anchor to the
    /// next point is free (si->checkMotion), and makes the last point it could
    /// reach the new anchor. Every motion from the anchor to the points it
    /// passes was checked, so the original is swept onto the result through
    /// free space. Every motion of the result passed si->checkMotion. The
    /// result is never longer than \p path.
    ///
    /// Unlike the authors' code it needs no distance field and never adds a
    /// point whose motions were not checked. When \p ptc fires it returns the
    /// result of the last finished pass (\p path itself if none finished).
    ompl::geometric::PathGeometric shortenPath(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                               const ompl::base::PlannerTerminationCondition &ptc);
} // namespace ctopprm
