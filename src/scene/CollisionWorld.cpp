#include <ctopprm/scene/CollisionWorld.h>

#include "scene/HullDistance.h"
#include "scene/PrimitiveDistance.h"
#include "scene/PrimitiveWorld.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace ctopprm::scene
{
    namespace
    {
        using Transform = fcl::Transform3d;

        Transform translation(const Eigen::Vector3d &t)
        {
            Transform tf = Transform::Identity();
            tf.translation() = t;
            return tf;
        }

        struct ObjectMaker
        {
            std::unique_ptr<fcl::CollisionObjectd> operator()(const Box &b) const
            {
                Transform tf = translation(b.center);
                tf.linear() = b.rotation;
                return make(std::make_shared<fcl::Boxd>(b.size), tf);
            }
            std::unique_ptr<fcl::CollisionObjectd> operator()(const Cylinder &c) const
            {
                const Eigen::Vector3d center(c.center.x(), c.center.y(), 0.5 * (c.zMin + c.zMax));
                return make(std::make_shared<fcl::Cylinderd>(c.radius, c.zMax - c.zMin), translation(center));
            }
            std::unique_ptr<fcl::CollisionObjectd> operator()(const Sphere &s) const
            {
                return make(std::make_shared<fcl::Sphered>(s.radius), translation(s.center));
            }
            std::unique_ptr<fcl::CollisionObjectd> operator()(const Mesh &m) const
            {
                auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
                std::vector<fcl::Triangle> triangles;
                triangles.reserve(m.triangles.size());
                for (const auto &t : m.triangles)
                    triangles.emplace_back(t[0], t[1], t[2]);
                model->beginModel();
                model->addSubModel(m.vertices, triangles);
                model->endModel();
                return make(model, Transform::Identity());
            }

            static std::unique_ptr<fcl::CollisionObjectd> make(std::shared_ptr<fcl::CollisionGeometryd> geometry,
                                                               const Transform &tf)
            {
                auto object = std::make_unique<fcl::CollisionObjectd>(std::move(geometry), tf);
                object->computeAABB();
                return object;
            }
        };

        /// Every edge shared by exactly two triangles: the mesh encloses a volume.
        bool watertight(const Mesh &m)
        {
            std::map<std::pair<int, int>, int> edges;
            for (const auto &t : m.triangles)
                for (int i = 0; i < 3; ++i)
                    ++edges[std::minmax(t[static_cast<std::size_t>(i)], t[static_cast<std::size_t>((i + 1) % 3)])];
            return std::all_of(edges.begin(), edges.end(), [](const auto &e) { return e.second == 2; });
        }

        /// Whether the ray from \p origin along \p direction crosses triangle \p t (Moller-Trumbore).
        bool crosses(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
                     const std::array<Eigen::Vector3d, 3> &t)
        {
            const Eigen::Vector3d e1 = t[1] - t[0];
            const Eigen::Vector3d e2 = t[2] - t[0];
            const Eigen::Vector3d p = direction.cross(e2);
            const double det = e1.dot(p);
            if (std::abs(det) < 1e-14)
                return false;
            const Eigen::Vector3d s = origin - t[0];
            const double u = s.dot(p) / det;
            if (u < 0.0 || u > 1.0)
                return false;
            const Eigen::Vector3d q = s.cross(e1);
            const double v = direction.dot(q) / det;
            if (v < 0.0 || u + v > 1.0)
                return false;
            return e2.dot(q) / det > 0.0;
        }

        /// \p o as a primitive of the analytic back end; nothing for a mesh.
        std::optional<PrimitiveWorld::Primitive> asPrimitive(const Obstacle &o)
        {
            return std::visit(
                [](const auto &shape) -> std::optional<PrimitiveWorld::Primitive> {
                    if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, Mesh>)
                        return std::nullopt;
                    else
                        return shape;
                },
                o);
        }

        bool collides(const fcl::BroadPhaseCollisionManagerd &manager, fcl::CollisionObjectd &query)
        {
            fcl::DefaultCollisionData<double> data;
            manager.collide(&query, &data, fcl::DefaultCollisionFunction);
            return data.result.isCollision();
        }
    } // namespace

    CollisionWorld::CollisionWorld(const std::vector<Obstacle> &obstacles, CollisionBackend backend)
        : manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>())
    {
        std::vector<PrimitiveWorld::Primitive> primitives;
        for (const auto &o : obstacles)
        {
            if (const auto primitive = asPrimitive(o); primitive && backend == CollisionBackend::Analytic)
            {
                primitives.push_back(*primitive);
                continue;
            }
            objects_.push_back(std::visit(ObjectMaker{}, o));
            const auto *mesh = std::get_if<Mesh>(&o);
            if (mesh == nullptr || !watertight(*mesh))
                continue;
            SolidMesh solid{bounds(*mesh), {}};
            for (const auto &t : mesh->triangles)
                solid.triangles.push_back({mesh->vertices[static_cast<std::size_t>(t[0])],
                                           mesh->vertices[static_cast<std::size_t>(t[1])],
                                           mesh->vertices[static_cast<std::size_t>(t[2])]});
            solids_.push_back(std::move(solid));
        }
        std::vector<fcl::CollisionObjectd *> raw;
        for (auto &o : objects_)
            raw.push_back(o.get());
        manager_->registerObjects(raw);
        manager_->setup();
        if (backend == CollisionBackend::Analytic)
            primitives_ = std::make_unique<PrimitiveWorld>(std::move(primitives));
    }

    CollisionWorld::~CollisionWorld() = default;

    std::size_t CollisionWorld::obstacleCount() const
    {
        return objects_.size() + (primitives_ ? primitives_->size() : 0);
    }

    bool CollisionWorld::insideSolidMesh(const Eigen::Vector3d &point) const
    {
        // Parity of the crossings of a ray in a direction no axis-aligned face or edge shares.
        const Eigen::Vector3d direction = Eigen::Vector3d(1.0, 0.3713, 0.1234).normalized();
        for (const auto &solid : solids_)
        {
            if (!solid.bounds.contains(point))
                continue;
            std::size_t crossings = 0;
            for (const auto &t : solid.triangles)
                crossings += crosses(point, direction, t) ? 1 : 0;
            if (crossings % 2 == 1)
                return true;
        }
        return false;
    }

    bool CollisionWorld::sphereFree(const Eigen::Vector3d &center, double radius) const
    {
        return capsuleFree(center, center, radius);
    }

    bool CollisionWorld::capsuleFree(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const
    {
        // A segment that touches no surface is inside a solid mesh all along or
        // not at all. Asked of every check: a world of primitives skips the call.
        if (!solids_.empty() && (insideSolidMesh(a) || (b != a && insideSolidMesh(b))))
            return false;
        if (primitives_ && !primitives_->free(a, b, radius))
            return false;
        if (objects_.empty())
            return true;
        const Eigen::Vector3d axis = b - a;
        const double length = axis.norm();
        Transform tf = translation(0.5 * (a + b));
        std::shared_ptr<fcl::CollisionGeometryd> shape;
        if (length < 1e-12)
            shape = std::make_shared<fcl::Sphered>(radius);
        else
        {
            shape = std::make_shared<fcl::Capsuled>(radius, length);
            tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
        }
        fcl::CollisionObjectd query(shape, tf);
        query.computeAABB();
        return !collides(*manager_, query);
    }

    bool CollisionWorld::hullFree(const Eigen::Vector3d *points, std::size_t count, double radius) const
    {
        if (count == 0 || count > maxHullPoints)
            throw std::invalid_argument("CollisionWorld::hullFree: " + std::to_string(count) +
                                        " points, expected 1 to " + std::to_string(maxHullPoints));
        return primitives_ && objects_.empty() && solids_.empty() && primitives_->hullFree(points, count, radius);
    }

    double CollisionWorld::distance(const Eigen::Vector3d &point) const
    {
        if (insideSolidMesh(point))
            return 0.0;
        const double nearestPrimitive =
            primitives_ ? primitives_->distance(point) : std::numeric_limits<double>::infinity();
        if (objects_.empty())
            return nearestPrimitive;
        // Unsigned distance only: Debian's FCL aborts on signed distance
        // against meshes, and inside an obstacle 0 is all a caller needs.
        fcl::CollisionObjectd query(std::make_shared<fcl::Sphered>(1e-9), translation(point));
        query.computeAABB();
        fcl::DefaultDistanceData<double> data;
        data.request.enable_signed_distance = false;
        manager_->distance(&query, &data, fcl::DefaultDistanceFunction);
        return std::min(nearestPrimitive, std::max(0.0, data.result.min_distance));
    }
} // namespace ctopprm::scene
