#include <ctopprm/scene/ResolutionMotionValidator.h>

#include <ompl/base/SpaceInformation.h>

#include <cmath>

namespace ctopprm::scene
{
    ResolutionMotionValidator::ResolutionMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                         std::shared_ptr<const CollisionWorld> world,
                                                         double robotRadius, RobotPosition position, double resolution)
        : ompl::base::MotionValidator(si)
        , world_(std::move(world))
        , robotRadius_(robotRadius)
        , position_(position)
        , resolution_(resolution)
    {}

    unsigned int ResolutionMotionValidator::steps(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const double length = (position_(s2) - position_(s1)).norm();
        return std::max(1u, static_cast<unsigned int>(std::ceil(length / resolution_)));
    }

    unsigned int ResolutionMotionValidator::firstBlockedStep(const ompl::base::State *s1, const ompl::base::State *s2,
                                                             unsigned int n) const
    {
        if (!si_->satisfiesBounds(s1) || !si_->satisfiesBounds(s2))
            return 0;
        const Eigen::Vector3d a = position_(s1);
        const Eigen::Vector3d b = position_(s2);
        for (unsigned int i = 0; i <= n; ++i)
            if (!world_->sphereFree(a + (b - a) * (static_cast<double>(i) / n), robotRadius_))
                return i;
        return n + 1;
    }

    bool ResolutionMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const unsigned int n = steps(s1, s2);
        const bool ok = firstBlockedStep(s1, s2, n) > n;
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    bool ResolutionMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                                std::pair<ompl::base::State *, double> &lastValid) const
    {
        const unsigned int n = steps(s1, s2);
        const unsigned int blocked = firstBlockedStep(s1, s2, n);
        if (blocked > n)
        {
            ++valid_;
            return true;
        }
        ++invalid_;
        lastValid.second = blocked == 0 ? 0.0 : static_cast<double>(blocked - 1) / n;
        if (lastValid.first != nullptr)
            si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        return false;
    }
} // namespace ctopprm::scene
