#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <optional>
#include <vector>

namespace ctopprm
{
    class StatePool;

    /// Uniform visibility deformation (Zhou et al., RAPTOR, T-RO 2021; used
    /// by CTopPRM): two paths with common ends are in one class when one can
    /// be swept onto the other by straight chords a(s)-b(s) that are all free.
    /// Both paths are sampled at n = ceil(max(|a|, |b|) / uvdResolution) + 1
    /// arc-length fractions, and chords are tested through si->checkMotion
    /// (so a user's motion validator decides).
    ///
    /// When every chord of equal fractions is free the paths are deformable
    /// (the paper's test). Beyond it, the sweep may let one path run ahead of
    /// the other: a monotone matching of the samples, each step advancing one
    /// path or both by one sample and never more than ceil(||a| - |b|| /
    /// uvdResolution) + 1 samples apart, every matched chord free, found
    /// greedily from the start with the step of equal fractions first. That covers the gap between
    /// normalised and absolute arc length: two taut paths round the same
    /// corner, one a little longer, are one class although at equal fractions
    /// one is past the corner and the other is not. Because the matching is
    /// monotone, two paths through different windows stay distinct whatever
    /// their lengths (no point may be matched far ahead and the next far
    /// behind). A chord also counts as free when its points every
    /// uvdResolution are valid states, as in the paper's point-wise checks:
    /// taut paths round one corner differ by chords that cut the corner by a
    /// millimetre, which an exact motion validator rejects. A chord no longer
    /// than uvdResolution is below the check's resolution and free whatever
    /// the validity of its ends, so a path and a copy of it are one class even
    /// where a discrete motion validator let the path graze an obstacle.
    ///
    /// Symmetric: uvdDeformable(a, b) == uvdDeformable(b, a). True when
    /// deformable, false when not; nothing when \p ptc fired before the
    /// answer was known.
    std::optional<bool> uvdDeformable(const ompl::geometric::PathGeometric &a, const ompl::geometric::PathGeometric &b,
                                      double uvdResolution, const ompl::base::PlannerTerminationCondition &ptc);
    /// uvdDeformable() with its scratch states (a chord's ends and points,
    /// a hull's corners) from \p pool, of the paths' space: the filtering
    /// makes thousands of checks a solve, and four states made and freed
    /// for each cost the poles more than the hulls saved.
    std::optional<bool> uvdDeformable(const ompl::geometric::PathGeometric &a, const ompl::geometric::PathGeometric &b,
                                      double uvdResolution, const ompl::base::PlannerTerminationCondition &ptc,
                                      StatePool &pool);

    /// The paper's UVD test alone: whether every chord of equal fractions is
    /// free, tested coarse to fine, runs of them put to hull certificates
    /// where the validator has them. True implies uvdDeformable() is true;
    /// false says nothing of it. Nothing when \p ptc fired first.
    std::optional<bool> uvdEqualFractionsFree(const ompl::geometric::PathGeometric &a,
                                              const ompl::geometric::PathGeometric &b, double uvdResolution,
                                              const ompl::base::PlannerTerminationCondition &ptc);
    /// uvdEqualFractionsFree() with its scratch states from \p pool.
    std::optional<bool> uvdEqualFractionsFree(const ompl::geometric::PathGeometric &a,
                                              const ompl::geometric::PathGeometric &b, double uvdResolution,
                                              const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool);

    /// Calls \p visit(k) for the fractions k = 0..n-1 in the order in which
    /// uvdEqualFractionsFree() tests them: every 2^j-th index for decreasing
    /// j, each index once, so a blocked region is met after a few tests
    /// whatever its place along the paths. Stops when \p visit returns false;
    /// returns whether every index was visited. Needs no memory, so a chord
    /// of a million points costs only the points tested.
    template <typename Visit> bool forEachCoarseToFine(std::size_t n, Visit &&visit)
    {
        if (n == 0)
            return true;
        std::size_t top = 1;
        while (top * 2 < n)
            top *= 2;
        for (std::size_t k = 0; k < n; k += top)
            if (!visit(k))
                return false;
        for (std::size_t step = top / 2; step >= 1; step /= 2)
            for (std::size_t k = step; k < n; k += 2 * step)
                if (!visit(k))
                    return false;
        return true;
    }
} // namespace ctopprm
