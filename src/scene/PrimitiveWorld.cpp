#include "scene/PrimitiveWorld.h"

#include "scene/PrimitiveDistance.h"

#include <algorithm>
#include <limits>

namespace ctopprm::scene
{
    namespace
    {
        /// Whether segment a-b misses \p box grown by \p margin on every side
        /// (slabs): then no point of it is within margin of the box, so a
        /// long query's swept bounds overlapping the box's costs no distance.
        bool missesGrownBox(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const AlignedBox &box, double margin)
        {
            double enter = 0.0;
            double leave = 1.0;
            for (int k = 0; k < 3; ++k)
            {
                const double low = box.min[k] - margin;
                const double high = box.max[k] + margin;
                const double d = b[k] - a[k];
                if (d == 0.0)
                {
                    if (a[k] < low || a[k] > high)
                        return true;
                    continue;
                }
                double t0 = (low - a[k]) / d;
                double t1 = (high - a[k]) / d;
                if (t0 > t1)
                    std::swap(t0, t1);
                enter = std::max(enter, t0);
                leave = std::min(leave, t1);
                if (enter > leave)
                    return true;
            }
            return false;
        }
    } // namespace

    PrimitiveWorld::PrimitiveWorld(std::vector<Primitive> primitives)
        : primitives_(std::move(primitives)), bounds_(boundsOf(primitives_)), tree_(bounds_)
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
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
        const AlignedBox swept{a.cwiseMin(b) - r, a.cwiseMax(b) + r};
        return tree_.visitOverlapping(swept, [&](std::uint32_t i) {
            const auto &box = bounds_[i];
            if ((box.min.array() > swept.max.array()).any() || (box.max.array() < swept.min.array()).any())
                return true;
            // A cube's margin holds the ball's; the nanometre more keeps a
            // rounding in the slabs from passing a touching segment.
            if (missesGrownBox(a, b, box, radius + 1e-9))
                return true;
            // Touching counts as a collision, as FCL's does.
            return std::visit([&](const auto &shape) { return segmentDistance(a, b, shape); }, primitives_[i]) > radius;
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
