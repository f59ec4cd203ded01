#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <optional>
#include <vector>

namespace ctopprm
{
    /// Uniform visibility deformation (Zhou et al., RAPTOR, T-RO 2021; used
    /// by CTopPRM): two paths with common ends are in one class when, for
    /// every arc-length fraction s, the straight motion from a(s) to b(s) is
    /// free. Both paths are sampled at n = ceil(max(|a|, |b|) / uvdResolution) + 1
    /// fractions; the motions are tested coarse to fine through
    /// si->checkMotion (so a user's motion validator decides) and the test
    /// stops at the first blocked one.
    ///
    /// A blocked a(s)-b(s) is forgiven when a(s) sees a point of b at most
    /// ceil(||a| - |b|| / uvdResolution) + 1 samples away: that covers the gap
    /// between normalised and absolute arc length and the sampling. Without
    /// it, two taut paths round the same corner (the output of shortening)
    /// differ by a chord that cuts the corner by a millimetre, which an exact
    /// motion validator rejects, and one class is reported twice. The paper's
    /// point-wise checks at Delta d let such chords pass in the same way.
    ///
    /// True when deformable, false when not; nothing when \p ptc fired
    /// before the answer was known.
    std::optional<bool> uvdDeformable(const ompl::geometric::PathGeometric &a, const ompl::geometric::PathGeometric &b,
                                      double uvdResolution, const ompl::base::PlannerTerminationCondition &ptc);

    /// The order in which uvdDeformable() tests the fractions 0..n-1: every
    /// 2^k-th index for decreasing k, each index once, so a blocked region is
    /// met after a few tests whatever its place along the paths.
    std::vector<std::size_t> coarseToFineOrder(std::size_t n);
} // namespace ctopprm
