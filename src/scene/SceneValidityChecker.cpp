#include <ctopprm/scene/SceneValidityChecker.h>

#include "pipeline/StateBounds.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace ctopprm::scene
{
    Eigen::Vector3d RobotPosition::operator()(const ompl::base::State *state) const
    {
        const auto *v = state->as<ompl::base::RealVectorStateSpace::StateType>();
        return {v->values[0], v->values[1], dimension == 2 ? planeHeight : v->values[2]};
    }

    SceneValidityChecker::SceneValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                               std::shared_ptr<const CollisionWorld> world, double robotRadius,
                                               RobotPosition position, std::shared_ptr<const CollisionWorld> reachable)
        : ompl::base::StateValidityChecker(si)
        , world_(std::move(world))
        , reachable_(reachable ? std::move(reachable) : world_)
        , robotRadius_(robotRadius)
        , position_(position)
        , plainBounds_(plainRealVectorBounds(*si))
    {
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    bool SceneValidityChecker::isValid(const ompl::base::State *state) const
    {
        return satisfiesBounds(*si_, plainBounds_, state) && reachable_->sphereFree(position_(state), robotRadius_);
    }

    double SceneValidityChecker::clearance(const ompl::base::State *state) const
    {
        return world_->distance(position_(state)) - robotRadius_;
    }
} // namespace ctopprm::scene
