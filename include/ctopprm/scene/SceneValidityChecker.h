#pragma once

#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/RobotPosition.h>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorBounds.h>

#include <memory>

namespace ctopprm::scene
{
    /// Valid means inside the space's bounds and at least the robot radius
    /// away from every obstacle of the world.
    class SceneValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /// With \p reachable, validity asks only its obstacles: those of \p
        /// world the robot can come within its radius of (makeSceneSpace()),
        /// which gives the same verdicts in fewer tests; the clearance is
        /// measured to every obstacle of \p world.
        SceneValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const CollisionWorld> world,
                             double robotRadius, RobotPosition position,
                             std::shared_ptr<const CollisionWorld> reachable = nullptr);

        bool isValid(const ompl::base::State *state) const override;

        /// Distance from the robot's surface to the nearest obstacle (negative when it overlaps one).
        double clearance(const ompl::base::State *state) const override;

    private:
        std::shared_ptr<const CollisionWorld> world_;
        std::shared_ptr<const CollisionWorld> reachable_; ///< world_ when none was given
        double robotRadius_;
        RobotPosition position_;
        const ompl::base::RealVectorBounds *plainBounds_; ///< for the bounds test without a virtual call
    };
} // namespace ctopprm::scene
