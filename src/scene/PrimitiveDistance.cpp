#include "scene/PrimitiveDistance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace ctopprm::scene
{
    namespace
    {
        /// The closest point of segment a-b to p, as the segment parameter in [0, 1].
        double closestParameter(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &p)
        {
            const Eigen::Vector3d d = b - a;
            const double dd = d.squaredNorm();
            return dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
        }

        /// The distance of segment q0-(q0 + d) in a box's frame to the box [-h, h].
        double boxFrameDistance(const Eigen::Vector3d &q0, const Eigen::Vector3d &d, const Eigen::Vector3d &h)
        {
            std::array<double, 8> cuts{};
            std::size_t n = 0;
            cuts[n++] = 0.0;
            for (int i = 0; i < 3; ++i)
                if (d[i] != 0.0)
                    for (const double side : {-h[i], h[i]})
                    {
                        const double t = (side - q0[i]) / d[i];
                        if (t > 0.0 && t < 1.0)
                            cuts[n++] = t;
                    }
            cuts[n++] = 1.0;
            // At most eight: an insertion sort.
            for (std::size_t i = 1; i < n; ++i)
                for (std::size_t j = i; j > 0 && cuts[j - 1] > cuts[j]; --j)
                    std::swap(cuts[j - 1], cuts[j]);
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k + 1 < n; ++k)
            {
                const double lo = cuts[k];
                const double hi = cuts[k + 1];
                const double mid = 0.5 * (lo + hi);
                // The piece's quadratic A t^2 + B t + C from its active terms (alpha + beta t)^2.
                double qa = 0.0, qb = 0.0, qc = 0.0;
                for (int i = 0; i < 3; ++i)
                {
                    const double at = q0[i] + mid * d[i];
                    if (at <= h[i] && at >= -h[i])
                        continue;
                    const double alpha = q0[i] - (at > h[i] ? h[i] : -h[i]);
                    qa += d[i] * d[i];
                    qb += 2.0 * alpha * d[i];
                    qc += alpha * alpha;
                }
                const double t = qa > 0.0 ? std::clamp(-qb / (2.0 * qa), lo, hi) : lo;
                best = std::min(best, std::max(0.0, (qa * t + qb) * t + qc));
            }
            return std::sqrt(best);
        }
    } // namespace

    double segmentDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Box &box)
    {
        // In the box's frame the squared distance is sum_i max(0, |q_i(t)| - h_i)^2
        // with q(t) = q0 + t d: each term switches piece where q_i(t) = +-h_i.
        const Eigen::Vector3d q0 = box.rotation.transpose() * (a - box.center);
        const Eigen::Vector3d h = 0.5 * box.size;
        // A point (a state's check) has one piece, its constant term: the
        // sum below, in its order, so the same distance to the bit. A
        // coordinate that is not finite takes the pieces, which find the
        // point touching (fail closed).
        if (a == b && std::isfinite(q0.x()) && std::isfinite(q0.y()) && std::isfinite(q0.z()))
        {
            double squared = 0.0;
            for (int i = 0; i < 3; ++i)
                if (!(q0[i] <= h[i] && q0[i] >= -h[i]))
                {
                    const double alpha = q0[i] - (q0[i] > h[i] ? h[i] : -h[i]);
                    squared += alpha * alpha;
                }
            return std::sqrt(std::max(0.0, squared));
        }
        return boxFrameDistance(q0, box.rotation.transpose() * (b - a), h);
    }

    bool segmentFarther(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Box &box, double radius)
    {
        if (a == b || !a.allFinite() || !b.allFinite())
            return segmentDistance(a, b, box) > radius;
        const Eigen::Vector3d q0 = box.rotation.transpose() * (a - box.center);
        const Eigen::Vector3d d = box.rotation.transpose() * (b - a);
        const Eigen::Vector3d h = 0.5 * box.size;
        // A segment that misses the box grown by the radius on some axis at
        // each of its points is farther. One that meets the box grown by
        // the radius along one axis only (a slab of the box's cross) is
        // nearer. Either is known from the parameters where the segment
        // crosses the planes of the slabs, and the exact distance is left
        // for a segment that passes an edge or a corner. The margin lies
        // far above the rounding of either test (1e-16 of these
        // magnitudes), so this answers as the distance would.
        const double margin = 1e-9 * (1.0 + radius + h.maxCoeff() + q0.cwiseAbs().maxCoeff() + d.cwiseAbs().maxCoeff());
        // Where on the segment it lies within each slab of the box (core)
        // and of the box grown by the radius (grown), both shrunk by the
        // margin; empty when from > to.
        std::array<double, 3> coreFrom{}, coreTo{}, grownFrom{}, grownTo{};
        double enter = 0.0;
        double leave = 1.0;
        for (int i = 0; i < 3; ++i)
        {
            const double reach = h[i] + radius;
            // A direction too small for its reciprocal is parallel: it moves
            // the segment less than the margin along the axis.
            if (std::abs(d[i]) < 1e-200)
            {
                const double offset = std::abs(q0[i]);
                if (offset > reach + margin)
                    return true;
                coreFrom[i] = grownFrom[i] = 0.0;
                coreTo[i] = offset <= h[i] - margin ? 1.0 : -1.0;
                grownTo[i] = offset <= reach - margin ? 1.0 : -1.0;
                continue;
            }
            const double inverse = 1.0 / d[i];
            // Where the segment lies within +-x along the axis; none for x < 0.
            auto crossing = [&](double x, double &from, double &to) {
                if (x < 0.0)
                {
                    from = 1.0;
                    to = -1.0;
                    return;
                }
                from = (-x - q0[i]) * inverse;
                to = (x - q0[i]) * inverse;
                if (from > to)
                    std::swap(from, to);
            };
            double from = 0.0;
            double to = 0.0;
            crossing(reach + margin, from, to);
            enter = std::max(enter, from);
            leave = std::min(leave, to);
            if (enter > leave)
                return true;
            crossing(h[i] - margin, coreFrom[i], coreTo[i]);
            crossing(reach - margin, grownFrom[i], grownTo[i]);
        }
        for (int i = 0; i < 3; ++i)
        {
            const int j = (i + 1) % 3;
            const int k = (i + 2) % 3;
            const double from = std::max({0.0, grownFrom[i], coreFrom[j], coreFrom[k]});
            const double to = std::min({1.0, grownTo[i], coreTo[j], coreTo[k]});
            if (from <= to)
                return false;
        }
        return boxFrameDistance(q0, d, h) > radius;
    }

    namespace
    {
        /// segmentDistance() of a cylinder; with \p radius, a value on the
        /// same side of it as the distance (> radius exactly when the
        /// distance is), found by a search that stops once the side is known.
        double cylinderDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Cylinder &cylinder,
                                std::optional<double> radius)
        {
            auto at = [&](double t) {
                const Eigen::Vector3d p = a + t * (b - a);
                const double radial = std::max(0.0, (p.head<2>() - cylinder.center).norm() - cylinder.radius);
                const double axial = std::max({0.0, cylinder.zMin - p.z(), p.z() - cylinder.zMax});
                // Beside the side (every planar robot's case) the distance is
                // the radial one, as hypot gives it, without the library's call.
                return axial == 0.0 ? radial : std::hypot(radial, axial);
            };
            const bool withinHeight =
                std::min(a.z(), b.z()) >= cylinder.zMin && std::max(a.z(), b.z()) <= cylinder.zMax;
            if (withinHeight)
            {
                // Only the distance to the axis matters: closest approach in the plane.
                const Eigen::Vector3d axisPoint(cylinder.center.x(), cylinder.center.y(), 0.0);
                Eigen::Vector3d flatA = a, flatB = b;
                flatA.z() = flatB.z() = 0.0;
                return at(closestParameter(flatA, flatB, axisPoint));
            }
            // A point above or below: every step of the search would ask it again.
            if (a == b)
                return at(0.0);
            const double ends = std::min(at(0.0), at(1.0));
            if (radius && ends <= *radius)
                return ends;
            // The distance to a convex solid is convex along a segment, and
            // it changes no faster than the point moves, |b - a| a unit of t:
            // no distance on [lo, hi] is below the least found minus that
            // times hi - lo. Once that bound clears the radius by far more
            // than the evaluations' rounding, every later value does too (a
            // robot's motion near a pole's top: a few steps, not sixty).
            const double slope = (b - a).norm();
            const double margin = radius ? 1e-9 * (1.0 + a.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff() +
                                                   cylinder.center.cwiseAbs().maxCoeff() + std::abs(cylinder.zMin) +
                                                   std::abs(cylinder.zMax) + cylinder.radius + std::abs(*radius))
                                         : 0.0;
            constexpr double ratio = 0.6180339887498949;
            double lo = 0.0, hi = 1.0;
            double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
            double f1 = at(x1), f2 = at(x2);
            while (hi - lo > 1e-12)
            {
                // The least of f1 and f2 never grows from step to step.
                const double least = std::min(f1, f2);
                if (radius && (least <= *radius || least - slope * (hi - lo) > *radius + margin))
                    return least;
                if (f1 <= f2)
                {
                    hi = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = hi - ratio * (hi - lo);
                    f1 = at(x1);
                }
                else
                {
                    lo = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = lo + ratio * (hi - lo);
                    f2 = at(x2);
                }
            }
            return std::min({f1, f2, ends});
        }
    } // namespace

    double segmentDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Cylinder &cylinder)
    {
        return cylinderDistance(a, b, cylinder, std::nullopt);
    }

    double segmentDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Sphere &sphere)
    {
        const Eigen::Vector3d p = a + closestParameter(a, b, sphere.center) * (b - a);
        return std::max(0.0, (p - sphere.center).norm() - sphere.radius);
    }

    bool segmentFarther(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Cylinder &cylinder, double radius)
    {
        return cylinderDistance(a, b, cylinder, radius) > radius;
    }

    bool segmentFarther(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Sphere &sphere, double radius)
    {
        return segmentDistance(a, b, sphere) > radius;
    }

    AlignedBox bounds(const Box &box)
    {
        const Eigen::Vector3d half = 0.5 * (box.rotation.cwiseAbs() * box.size);
        return {box.center - half, box.center + half};
    }

    AlignedBox bounds(const Cylinder &cylinder)
    {
        return {{cylinder.center.x() - cylinder.radius, cylinder.center.y() - cylinder.radius, cylinder.zMin},
                {cylinder.center.x() + cylinder.radius, cylinder.center.y() + cylinder.radius, cylinder.zMax}};
    }

    AlignedBox bounds(const Sphere &sphere)
    {
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(sphere.radius);
        return {sphere.center - r, sphere.center + r};
    }

    AlignedBox bounds(const Mesh &mesh)
    {
        const double inf = std::numeric_limits<double>::infinity();
        AlignedBox box{Eigen::Vector3d::Constant(inf), Eigen::Vector3d::Constant(-inf)};
        for (const auto &v : mesh.vertices)
        {
            box.min = box.min.cwiseMin(v);
            box.max = box.max.cwiseMax(v);
        }
        return box;
    }
} // namespace ctopprm::scene
