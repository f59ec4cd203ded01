#pragma once

#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/RobotPosition.h>

#include <ompl/base/MotionValidator.h>

#include <memory>

namespace ctopprm::scene
{
    /// The paper's discrete motion check: sphere positions at most
    /// \c resolution metres apart along the segment, both ends included.
    /// It can miss an obstacle thinner than the resolution; it exists for
    /// like-for-like comparisons with the paper's Delta d.
    class ResolutionMotionValidator : public ompl::base::MotionValidator
    {
    public:
        ResolutionMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                  std::shared_ptr<const CollisionWorld> world, double robotRadius,
                                  RobotPosition position, double resolution);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        /// Index of the first blocked step of the n-step discretisation, or n + 1 when all are free.
        unsigned int firstBlockedStep(const ompl::base::State *s1, const ompl::base::State *s2, unsigned int n) const;
        unsigned int steps(const ompl::base::State *s1, const ompl::base::State *s2) const;

        std::shared_ptr<const CollisionWorld> world_;
        double robotRadius_;
        RobotPosition position_;
        double resolution_;
    };
} // namespace ctopprm::scene
