#pragma once

#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/RobotPosition.h>

#include <ompl/base/MotionValidator.h>

#include <memory>

namespace ctopprm::scene
{
    /// Exact motion check for a sphere moving on a straight segment: its
    /// swept volume is a capsule, tested with one FCL query, so no thin wall
    /// is tunnelled through whatever the segment's length.
    class SweptSphereMotionValidator : public ompl::base::MotionValidator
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

    private:
        bool free(const ompl::base::State *s1, const ompl::base::State *s2) const;

        std::shared_ptr<const CollisionWorld> world_;
        double robotRadius_;
        RobotPosition position_;
    };
} // namespace ctopprm::scene
