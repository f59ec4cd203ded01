#include <ctopprm/scene/ResolutionMotionValidator.h>

#include "pipeline/StateBounds.h"
#include "scene/StateHull.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ctopprm::scene
{
    ResolutionMotionValidator::ResolutionMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                         std::shared_ptr<const CollisionWorld> world,
                                                         double robotRadius, RobotPosition position, double resolution,
                                                         Inflation inflation)
        : ompl::base::MotionValidator(si)
        , world_(std::move(world))
        , robotRadius_(robotRadius)
        , interiorRadius_(inflation == Inflation::Exact ? std::hypot(robotRadius, 0.5 * resolution) : robotRadius)
        , position_(position)
        , resolution_(resolution)
        , inflation_(inflation)
        , plainBounds_(plainRealVectorBounds(*si))
    {
        if (!(resolution > 0.0 && std::isfinite(resolution)))
            throw std::invalid_argument("ResolutionMotionValidator: the resolution must be positive and finite, got " +
                                        std::to_string(resolution));
        if (!(robotRadius > 0.0 && std::isfinite(robotRadius)))
            throw std::invalid_argument(
                "ResolutionMotionValidator: the robot radius must be positive and finite, got " +
                std::to_string(robotRadius));
    }

    std::vector<std::pair<double, double>> ResolutionMotionValidator::checkedSpheres(const ompl::base::State *s1,
                                                                                     const ompl::base::State *s2) const
    {
        const double length = (position_(s2) - position_(s1)).norm();
        const auto n = std::max(1.0, std::ceil(length / resolution_));
        // A motion of no length is its end state, which needs no inflation.
        const auto steps = length > 0.0 ? static_cast<unsigned int>(n) : 0u;
        std::vector<std::pair<double, double>> spheres;
        spheres.reserve(steps + 2);
        spheres.emplace_back(0.0, robotRadius_);
        if (inflation_ == Inflation::Exact)
            for (unsigned int i = 0; i < steps; ++i)
                spheres.emplace_back((i + 0.5) / n, interiorRadius_);
        else
            for (unsigned int i = 1; i < steps; ++i)
                spheres.emplace_back(i / n, robotRadius_);
        spheres.emplace_back(1.0, robotRadius_);
        return spheres;
    }

    std::size_t ResolutionMotionValidator::firstBlocked(const ompl::base::State *s1, const ompl::base::State *s2,
                                                        const std::vector<std::pair<double, double>> &spheres) const
    {
        if (!satisfiesBounds(*si_, plainBounds_, s1) || !satisfiesBounds(*si_, plainBounds_, s2))
            return 0;
        const Eigen::Vector3d a = position_(s1);
        const Eigen::Vector3d b = position_(s2);
        for (std::size_t i = 0; i < spheres.size(); ++i)
            if (!world_->sphereFree(a + (b - a) * spheres[i].first, spheres[i].second))
                return i;
        return spheres.size();
    }

    bool ResolutionMotionValidator::checkHull(const ompl::base::State *const *states, std::size_t count) const
    {
        return stateHullFree(*si_, plainBounds_, *world_, position_, states, count,
                             std::max(robotRadius_, interiorRadius_), "ResolutionMotionValidator::checkHull");
    }

    bool ResolutionMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const auto spheres = checkedSpheres(s1, s2);
        const bool ok = firstBlocked(s1, s2, spheres) == spheres.size();
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    bool ResolutionMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                                std::pair<ompl::base::State *, double> &lastValid) const
    {
        const auto spheres = checkedSpheres(s1, s2);
        const std::size_t blocked = firstBlocked(s1, s2, spheres);
        if (blocked == spheres.size())
        {
            ++valid_;
            return true;
        }
        ++invalid_;
        lastValid.second = blocked == 0 ? 0.0 : spheres[blocked - 1].first;
        if (lastValid.first != nullptr)
            si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        return false;
    }
} // namespace ctopprm::scene
