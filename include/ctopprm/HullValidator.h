#pragma once

/// \file
/// An optional second interface of a motion validator: one question for a
/// whole family of motions. CTopPRM's shortening sweeps a path onto a shorter
/// one by motions from an anchor to point after point of a segment, and each
/// of those motions is a checkMotion(); when the validator can certify the
/// triangle of the anchor and the segment at once, the points in it need no
/// question of their own. The planner asks only validators that implement it
/// (found by dynamic_cast), and its paths do not depend on the answers: a
/// certified motion is one checkMotion() would pass.

#include <ompl/base/State.h>

#include <cstddef>

namespace ctopprm
{
    /// Implemented by a motion validator (besides ompl::base::MotionValidator)
    /// that can vouch for every motion within the hull of a few states.
    class HullValidator
    {
    public:
        /// The most states checkHull() is given.
        static constexpr std::size_t maxStates = 4;

        virtual ~HullValidator() = default;

        /// True only when checkMotion(p, q) would return true for every two
        /// states p, q of the hull of \p states[0 .. count) (1 <= count <=
        /// maxStates): the smallest set that holds them and every
        /// StateSpace::interpolate() between two of its states, in a vector
        /// space their convex hull. False is "not shown", never unsafe: a
        /// validator may answer false whenever a certificate would cost more
        /// than it can say. Like checkMotion(), callable from several threads.
        virtual bool checkHull(const ompl::base::State *const *states, std::size_t count) const = 0;

        /// True when checkMotion() tests the whole motion exactly (its swept
        /// volume, up to rounding) rather than points along it: then every
        /// piece of a motion it passes passes too, and the planner need not
        /// ask it again. False, the default, is always safe: a discrete check
        /// tests other points of a piece than of the whole.
        virtual bool checksMotionsExactly() const { return false; }
    };
} // namespace ctopprm
