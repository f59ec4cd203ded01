#include "scene/StateHull.h"

#include "scene/HullDistance.h"

#include "pipeline/StateBounds.h"

#include <ctopprm/HullValidator.h>

#include <array>
#include <stdexcept>
#include <string>

namespace ctopprm::scene
{
    static_assert(HullValidator::maxStates <= maxHullPoints, "every hull a validator is asked about fits the world's");

    bool stateHullFree(const ompl::base::SpaceInformation &si, const ompl::base::RealVectorBounds *plainBounds,
                       const CollisionWorld &world, const RobotPosition &position,
                       const ompl::base::State *const *states, std::size_t count, double radius, const char *caller)
    {
        if (count == 0 || count > HullValidator::maxStates)
            throw std::invalid_argument(std::string(caller) + ": " + std::to_string(count) + " states, expected 1 to " +
                                        std::to_string(HullValidator::maxStates));
        std::array<Eigen::Vector3d, HullValidator::maxStates> points;
        for (std::size_t i = 0; i < count; ++i)
        {
            if (!satisfiesBounds(si, plainBounds, states[i]))
                return false;
            points[i] = position(states[i]);
        }
        return world.hullFree(points.data(), count, radius);
    }
} // namespace ctopprm::scene
