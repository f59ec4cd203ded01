#pragma once

// An oracle for the collision model: the clearance of a path computed from
// the scene's obstacles with closed-form point distances, independent of FCL
// and of the motion validators under test.

#include <ctopprm/scene/RobotPosition.h>
#include <ctopprm/scene/Scene.h>

#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace ctopprm::scene::testing
{
    /// Distance from \p p to \p obstacle, 0 inside it. A mesh is refused:
    /// the oracle would have to model solids and the shipped scenes have none.
    inline double distanceTo(const Obstacle &obstacle, const Eigen::Vector3d &p)
    {
        return std::visit(
            [&](const auto &o) -> double {
                using T = std::decay_t<decltype(o)>;
                if constexpr (std::is_same_v<T, Box>)
                {
                    const Eigen::Vector3d local = o.rotation.transpose() * (p - o.center);
                    return (local.cwiseAbs() - 0.5 * o.size).cwiseMax(0.0).norm();
                }
                else if constexpr (std::is_same_v<T, Cylinder>)
                {
                    const double radial = std::max(0.0, (p.head<2>() - o.center).norm() - o.radius);
                    const double axial = std::max({0.0, o.zMin - p.z(), p.z() - o.zMax});
                    return std::hypot(radial, axial);
                }
                else if constexpr (std::is_same_v<T, Sphere>)
                    return std::max(0.0, (p - o.center).norm() - o.radius);
                else
                    throw std::invalid_argument("IndependentClearance: meshes are not modelled");
            },
            obstacle);
    }

    /// The smallest distance from the robot's centre to any obstacle along
    /// \p path, sampled every \p step metres along each segment (the true
    /// minimum is at most r - sqrt(r^2 - step^2 / 4) lower).
    inline double pathClearance(const Scene &scene, const ompl::geometric::PathGeometric &path, double step = 0.005)
    {
        const RobotPosition position = scene.robotPosition();
        double clearance = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const Eigen::Vector3d a = position(path.getState(i));
            const Eigen::Vector3d b = position(path.getState(i + 1));
            const auto n = std::max(1.0, std::ceil((b - a).norm() / step));
            for (double k = 0; k <= n; ++k)
                for (const auto &o : scene.obstacles)
                    clearance = std::min(clearance, distanceTo(o, a + (b - a) * (k / n)));
        }
        return clearance;
    }
} // namespace ctopprm::scene::testing
