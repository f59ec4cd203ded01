#pragma once

#include <ctopprm/HullValidator.h>
#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/RobotPosition.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorBounds.h>

#include <memory>

namespace ctopprm::scene
{
    /// Exact motion check for a sphere moving on a straight segment: its
    /// swept volume is a capsule, tested with one FCL query, so no thin wall
    /// is tunnelled through whatever the segment's length. It also certifies
    /// the hull of a few states (HullValidator) where the world's obstacles
    /// are all primitives.
    class SweptSphereMotionValidator : public ompl::base::MotionValidator, public HullValidator
    {
    public:
        SweptSphereMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                   std::shared_ptr<const CollisionWorld> world, double robotRadius,
                                   RobotPosition position);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        /// On failure, \p lastValid gets the end of the longest free prefix,
        /// found by bisection to a millionth of the motion.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;
        /// Every state of the hull within the bounds (they are a box) and the
        /// robot's centre over the hull of the states' positions (an affine
        /// image) clear of every obstacle: CollisionWorld::hullFree().
        bool checkHull(const ompl::base::State *const *states, std::size_t count) const override;
        /// True: one capsule query covers the whole motion.
        bool checksMotionsExactly() const override { return true; }

    private:
        bool free(const ompl::base::State *s1, const ompl::base::State *s2) const;

        std::shared_ptr<const CollisionWorld> world_;
        double robotRadius_;
        RobotPosition position_;
        const ompl::base::RealVectorBounds *plainBounds_; ///< for the bounds test without a virtual call
    };
} // namespace ctopprm::scene
