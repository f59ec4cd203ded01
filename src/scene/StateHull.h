#pragma once

#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/RobotPosition.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorBounds.h>

#include <cstddef>

namespace ctopprm::scene
{
    /// The scene validators' HullValidator::checkHull(): every state within
    /// the bounds (a box, so the hull is too), and the hull of the robot's
    /// positions (an affine image of the states') farther than \p radius from
    /// every obstacle of \p world. \p plainBounds is plainRealVectorBounds(si)
    /// (pipeline/StateBounds.h). \p caller names the validator in the
    /// std::invalid_argument for a count outside 1..HullValidator::maxStates.
    bool stateHullFree(const ompl::base::SpaceInformation &si, const ompl::base::RealVectorBounds *plainBounds,
                       const CollisionWorld &world, const RobotPosition &position,
                       const ompl::base::State *const *states, std::size_t count, double radius, const char *caller);
} // namespace ctopprm::scene
