#include <ctopprm/scene/SweptSphereMotionValidator.h>

#include "pipeline/StateBounds.h"
#include "scene/StateHull.h"

#include <ompl/base/SpaceInformation.h>

namespace ctopprm::scene
{
    SweptSphereMotionValidator::SweptSphereMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                           std::shared_ptr<const CollisionWorld> world,
                                                           double robotRadius, RobotPosition position)
        : ompl::base::MotionValidator(si)
        , world_(std::move(world))
        , robotRadius_(robotRadius)
        , position_(position)
        , plainBounds_(plainRealVectorBounds(*si))
    {}

    bool SweptSphereMotionValidator::free(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        // The bounds are a box, so a segment between two states inside them stays inside.
        return satisfiesBounds(*si_, plainBounds_, s1) && satisfiesBounds(*si_, plainBounds_, s2) &&
               world_->capsuleFree(position_(s1), position_(s2), robotRadius_);
    }

    bool SweptSphereMotionValidator::checkHull(const ompl::base::State *const *states, std::size_t count) const
    {
        return stateHullFree(*si_, plainBounds_, *world_, position_, states, count, robotRadius_,
                             "SweptSphereMotionValidator::checkHull");
    }

    bool SweptSphereMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const bool ok = free(s1, s2);
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    bool SweptSphereMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                                 std::pair<ompl::base::State *, double> &lastValid) const
    {
        if (checkMotion(s1, s2))
            return true;
        // Bisection on the free prefix [s1, s1 + t (s2 - s1)].
        double lo = 0.0;
        double hi = 1.0;
        ompl::base::State *probe = si_->allocState();
        for (int i = 0; i < 20; ++i)
        {
            const double mid = 0.5 * (lo + hi);
            si_->getStateSpace()->interpolate(s1, s2, mid, probe);
            (free(s1, probe) ? lo : hi) = mid;
        }
        lastValid.second = lo;
        if (lastValid.first != nullptr)
            si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
        si_->freeState(probe);
        return false;
    }
} // namespace ctopprm::scene
