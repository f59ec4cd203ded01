#include "scene/HullDistance.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ctopprm::scene
{
    namespace
    {
        using Vector = Eigen::Vector3d;

        /// A GJK simplex: points of the Minkowski difference hull - shape.
        struct Simplex
        {
            std::array<Vector, 4> points{Vector::Zero(), Vector::Zero(), Vector::Zero(), Vector::Zero()};
            std::size_t size{0};
        };

        /// The point of segment a-b closest to the origin; \p kept gets the
        /// vertices that span it. The ends are copies: \p kept is often the
        /// simplex they come from.
        Vector closestOnSegment(const Vector a, const Vector b, Simplex &kept)
        {
            const Vector ab = b - a;
            const double along = -a.dot(ab);
            const double squared = ab.squaredNorm();
            if (along <= 0.0 || squared <= 0.0)
            {
                kept.points[0] = a;
                kept.size = 1;
                return a;
            }
            if (along >= squared)
            {
                kept.points[0] = b;
                kept.size = 1;
                return b;
            }
            kept.points[0] = a;
            kept.points[1] = b;
            kept.size = 2;
            return a + (along / squared) * ab;
        }

        /// The point of triangle a-b-c closest to the origin, by its Voronoi
        /// regions (Ericson, Real-Time Collision Detection, 5.1.5).
        Vector closestOnTriangle(const Vector a, const Vector b, const Vector c, Simplex &kept)
        {
            const Vector ab = b - a;
            const Vector ac = c - a;
            const double d1 = -ab.dot(a);
            const double d2 = -ac.dot(a);
            if (d1 <= 0.0 && d2 <= 0.0)
                return closestOnSegment(a, a, kept);
            const double d3 = -ab.dot(b);
            const double d4 = -ac.dot(b);
            if (d3 >= 0.0 && d4 <= d3)
                return closestOnSegment(b, b, kept);
            const double vc = d1 * d4 - d3 * d2;
            if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
                return closestOnSegment(a, b, kept);
            const double d5 = -ab.dot(c);
            const double d6 = -ac.dot(c);
            if (d6 >= 0.0 && d5 <= d6)
                return closestOnSegment(c, c, kept);
            const double vb = d5 * d2 - d1 * d6;
            if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
                return closestOnSegment(a, c, kept);
            const double va = d3 * d6 - d5 * d4;
            if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
                return closestOnSegment(b, c, kept);
            const double sum = va + vb + vc;
            // A triangle with no area reaches here only through rounding:
            // its nearest edge stands for it.
            if (!(sum > 0.0))
            {
                Simplex best;
                Vector nearest = closestOnSegment(a, b, best);
                for (const auto &[p, q] : {std::make_pair(b, c), std::make_pair(a, c)})
                {
                    Simplex edge;
                    const Vector onEdge = closestOnSegment(p, q, edge);
                    if (onEdge.squaredNorm() < nearest.squaredNorm())
                    {
                        nearest = onEdge;
                        best = edge;
                    }
                }
                kept = best;
                return nearest;
            }
            kept.points[0] = a;
            kept.points[1] = b;
            kept.points[2] = c;
            kept.size = 3;
            return a + ab * (vb / sum) + ac * (vc / sum);
        }

        /// Whether the origin and \p opposite lie on different sides of plane a-b-c (or the plane holds \p opposite).
        bool originOutside(const Vector &a, const Vector &b, const Vector &c, const Vector &opposite)
        {
            const Vector normal = (b - a).cross(c - a);
            const double origin = -a.dot(normal);
            const double other = (opposite - a).dot(normal);
            return origin * other < 0.0 || other == 0.0;
        }

        /// Replaces \p simplex by the vertices that span its point closest to
        /// the origin and returns that point; false in \p outside when the
        /// origin is inside the tetrahedron.
        Vector closest(Simplex &simplex, bool &outside)
        {
            outside = true;
            const auto &p = simplex.points;
            switch (simplex.size)
            {
            case 1:
                return p[0];
            case 2:
                return closestOnSegment(p[0], p[1], simplex);
            case 3:
                return closestOnTriangle(p[0], p[1], p[2], simplex);
            default:
                break;
            }
            const std::array<std::array<std::size_t, 4>, 4> faces{
                {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}}};
            bool anyOutside = false;
            Simplex best;
            Vector nearest = Vector::Zero();
            for (const auto &f : faces)
            {
                if (!originOutside(p[f[0]], p[f[1]], p[f[2]], p[f[3]]))
                    continue;
                Simplex face;
                const Vector onFace = closestOnTriangle(p[f[0]], p[f[1]], p[f[2]], face);
                if (!anyOutside || onFace.squaredNorm() < nearest.squaredNorm())
                {
                    nearest = onFace;
                    best = face;
                }
                anyOutside = true;
            }
            outside = anyOutside;
            if (anyOutside)
                simplex = best;
            return nearest;
        }

        /// Slack on the certificate: the segment tests it stands for compare
        /// distances computed another way, each within rounding of the true one.
        constexpr double certificateSlack = 1e-9;
        constexpr int maxIterations = 32;

        /// GJK on hull(points) - shape, where \p support(d) is the shape's
        /// point farthest along d and \p near(x) a point of the shape near x.
        ///
        /// It starts from the hull's centroid less the shape's point near it:
        /// the building's hull certificates took 16 % fewer simplex steps than
        /// from the first point less the box's centre, which is far from the
        /// hull beside a long wall (docs/benchmarks.md, "Session 20").
        template <typename Support, typename Near>
        bool farther(const Vector *points, std::size_t count, const Support &support, const Near &near, double radius)
        {
            const double bound = radius + certificateSlack;
            // The hull's point farthest along -d.
            auto hullSupport = [&](const Vector &d) {
                std::size_t best = 0;
                double lowest = points[0].dot(d);
                for (std::size_t i = 1; i < count; ++i)
                    if (const double along = points[i].dot(d); along < lowest)
                    {
                        lowest = along;
                        best = i;
                    }
                return points[best];
            };
            Simplex simplex;
            Vector centroid = points[0];
            for (std::size_t i = 1; i < count; ++i)
                centroid += points[i];
            centroid /= static_cast<double>(count);
            Vector v = centroid - near(centroid);
            for (int iteration = 0; iteration < maxIterations; ++iteration)
            {
                // v is a point of the difference: the distance is at most |v|.
                const double vv = v.squaredNorm();
                if (!(vv > radius * radius))
                    return false;
                const Vector w = hullSupport(v) - support(v);
                // Every point m of the difference has m . v >= w . v.
                const double vw = v.dot(w);
                if (vw > 0.0 && vw * vw > bound * bound * vv)
                    return true;
                if (vv - vw <= 1e-12 * vv)
                    return false;
                simplex.points[simplex.size++] = w;
                bool outside = true;
                v = closest(simplex, outside);
                if (!outside)
                    return false;
            }
            return false;
        }

        /// Whether the hull of the shadows of \p points on the plane z = 0
        /// is farther than \p bound from \p centre.
        bool shadowFarther(const Vector *points, std::size_t count, const Eigen::Vector2d &centre, double bound)
        {
            std::array<Eigen::Vector2d, maxHullPoints> q;
            q.fill(Eigen::Vector2d::Zero());
            const double bound2 = bound * bound;
            // The first shadow within the bound answers (a third of the poles'
            // certificates are refused), and a segment whose nearest point to
            // the centre is an end was answered by that end: only a nearest
            // point inside a segment costs a division. A NaN fails a
            // comparison and is never shown farther.
            for (std::size_t i = 0; i < count; ++i)
            {
                q[i] = points[i].head<2>() - centre;
                if (!(q[i].squaredNorm() > bound2))
                    return false;
            }
            for (std::size_t i = 0; i < count; ++i)
                for (std::size_t j = i + 1; j < count; ++j)
                {
                    const Eigen::Vector2d edge = q[j] - q[i];
                    const double along = -q[i].dot(edge);
                    const double length = edge.squaredNorm();
                    if (along > 0.0 && along < length && !((q[i] + (along / length) * edge).squaredNorm() > bound2))
                        return false;
                }
            // Far from every segment, the centre may still lie inside: in one
            // of the triangles of three shadows (closed).
            auto cross = [](const Eigen::Vector2d &u, const Eigen::Vector2d &v) {
                return u.x() * v.y() - u.y() * v.x();
            };
            for (std::size_t i = 0; i < count; ++i)
                for (std::size_t j = i + 1; j < count; ++j)
                    for (std::size_t k = j + 1; k < count; ++k)
                    {
                        const double a = cross(q[i], q[j]);
                        const double b = cross(q[j], q[k]);
                        const double c = cross(q[k], q[i]);
                        if ((a >= 0.0 && b >= 0.0 && c >= 0.0) || (a <= 0.0 && b <= 0.0 && c <= 0.0))
                            return false;
                    }
            return true;
        }
    } // namespace

    bool hullFarther(const Eigen::Vector3d *points, std::size_t count, const Box &shape, double radius)
    {
        const Vector half = 0.5 * shape.size;
        auto corner = [&](const Vector &local) {
            return Vector(local.x() < 0.0 ? -half.x() : half.x(), local.y() < 0.0 ? -half.y() : half.y(),
                          local.z() < 0.0 ? -half.z() : half.z());
        };
        // Walls and floors are mostly unrotated: the same corners without
        // the two products by the identity.
        auto clamped = [&](const Vector &local) { return Vector(local.cwiseMax(-half).cwiseMin(half)); };
        if (shape.rotation == Eigen::Matrix3d::Identity())
            return farther(
                points, count, [&](const Vector &d) { return Vector(shape.center + corner(d)); },
                [&](const Vector &x) { return Vector(shape.center + clamped(x - shape.center)); }, radius);
        auto support = [&](const Vector &d) {
            return Vector(shape.center + shape.rotation * corner(shape.rotation.transpose() * d));
        };
        auto near = [&](const Vector &x) {
            return Vector(shape.center + shape.rotation * clamped(shape.rotation.transpose() * (x - shape.center)));
        };
        return farther(points, count, support, near, radius);
    }

    bool hullFarther(const Eigen::Vector3d *points, std::size_t count, const Cylinder &shape, double radius)
    {
        // Within the cylinder's height (a planar robot beside a pole always
        // is) every point of the hull is nearest the axis at its own height,
        // so the distance is the plane's: from the axis to the hull of the
        // points' shadows, the nearest of the segments between them unless
        // the axis is inside. Exact where GJK took two to three steps (a
        // twentieth of a poles solve).
        if (std::all_of(points, points + count,
                        [&](const Vector &p) { return p.z() >= shape.zMin && p.z() <= shape.zMax; }))
            return shadowFarther(points, count, shape.center, radius + shape.radius + certificateSlack);
        // The capsule of the cylinder's axis and radius holds the cylinder,
        // and is the axis with the radii added: two polytopes, for which GJK
        // settles in a few steps (a round support needs many). Beside the
        // cylinder's side, as a planar robot always is, the two distances agree.
        const Vector bottom(shape.center.x(), shape.center.y(), shape.zMin);
        const Vector top(shape.center.x(), shape.center.y(), shape.zMax);
        auto support = [&](const Vector &d) { return d.z() < 0.0 ? bottom : top; };
        auto near = [&](const Vector &x) {
            return Vector(bottom.x(), bottom.y(), std::min(std::max(x.z(), shape.zMin), shape.zMax));
        };
        return farther(points, count, support, near, radius + shape.radius);
    }

    bool hullFarther(const Eigen::Vector3d *points, std::size_t count, const Sphere &shape, double radius)
    {
        // A sphere is its centre with the radii added.
        return farther(
            points, count, [&](const Vector &) { return shape.center; }, [&](const Vector &) { return shape.center; },
            radius + shape.radius);
    }
} // namespace ctopprm::scene
