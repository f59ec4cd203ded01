#include "scene/PrimitiveWorld.h"

#include "scene/HullDistance.h"
#include "scene/PrimitiveDistance.h"

#include <algorithm>
#include <limits>

namespace ctopprm::scene
{
    PrimitiveWorld::PrimitiveWorld(std::vector<Primitive> primitives)
        : primitives_(std::move(primitives)), bounds_(boundsOf(primitives_)), grid_(bounds_), tree_(bounds_)
    {}

    std::vector<AlignedBox> PrimitiveWorld::boundsOf(const std::vector<Primitive> &primitives)
    {
        std::vector<AlignedBox> result;
        result.reserve(primitives.size());
        for (const auto &p : primitives)
            result.push_back(std::visit([](const auto &shape) { return bounds(shape); }, p));
        return result;
    }

    bool PrimitiveWorld::free(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const
    {
        return a == b ? pointFree(a, radius) : segmentFree(a, b, radius);
    }

    bool PrimitiveWorld::pointFree(const Eigen::Vector3d &point, double radius) const
    {
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
        const AlignedBox swept{point - r, point + r};
        // Touching counts as a collision, as FCL's does.
        auto clear = [&](std::uint32_t i) {
            return std::visit([&](const auto &shape) { return segmentDistance(point, point, shape); }, primitives_[i]) >
                   radius;
        };
        // The grid for a state: a motion's box meets more cells, each listing
        // the walls it crosses again, and the tree was faster for motions.
        if (const auto inGrid = grid_.visitOverlapping(swept, clear))
            return *inGrid;
        return tree_.visitOverlapping(swept, clear);
    }

    bool PrimitiveWorld::segmentFree(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const
    {
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
        const AlignedBox swept{a.cwiseMin(b) - r, a.cwiseMax(b) + r};
        return tree_.visitOverlapping(swept, [&](std::uint32_t i) {
            return std::visit([&](const auto &shape) { return segmentFarther(a, b, shape, radius); }, primitives_[i]);
        });
    }

    bool PrimitiveWorld::hullFree(const Eigen::Vector3d *points, std::size_t count, double radius) const
    {
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
        AlignedBox swept{points[0], points[0]};
        for (std::size_t i = 1; i < count; ++i)
        {
            swept.min = swept.min.cwiseMin(points[i]);
            swept.max = swept.max.cwiseMax(points[i]);
        }
        swept.min -= r;
        swept.max += r;
        return tree_.visitOverlapping(swept, [&](std::uint32_t i) {
            return std::visit([&](const auto &shape) { return hullFarther(points, count, shape, radius); },
                              primitives_[i]);
        });
    }

    double PrimitiveWorld::distance(const Eigen::Vector3d &point) const
    {
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto &p : primitives_)
            nearest = std::min(nearest,
                               std::visit([&](const auto &shape) { return segmentDistance(point, point, shape); }, p));
        return nearest;
    }
} // namespace ctopprm::scene
