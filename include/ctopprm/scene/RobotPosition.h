#pragma once

#include <ompl/base/State.h>

#include <Eigen/Core>

namespace ctopprm::scene
{
    /// Where the robot's centre is for a state of a scene's space: an R^2
    /// state lifted to the plane height, or an R^3 state as it is.
    struct RobotPosition
    {
        unsigned int dimension{3};
        double planeHeight{0.0};

        Eigen::Vector3d operator()(const ompl::base::State *state) const;
    };
} // namespace ctopprm::scene
