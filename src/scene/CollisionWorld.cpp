#include <ctopprm/scene/CollisionWorld.h>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <limits>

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

        bool collides(const fcl::BroadPhaseCollisionManagerd &manager, fcl::CollisionObjectd &query)
        {
            fcl::DefaultCollisionData<double> data;
            manager.collide(&query, &data, fcl::DefaultCollisionFunction);
            return data.result.isCollision();
        }
    } // namespace

    CollisionWorld::CollisionWorld(const std::vector<Obstacle> &obstacles)
        : manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>())
    {
        for (const auto &o : obstacles)
            objects_.push_back(std::visit(ObjectMaker{}, o));
        std::vector<fcl::CollisionObjectd *> raw;
        for (auto &o : objects_)
            raw.push_back(o.get());
        manager_->registerObjects(raw);
        manager_->setup();
    }

    CollisionWorld::~CollisionWorld() = default;

    bool CollisionWorld::sphereFree(const Eigen::Vector3d &center, double radius) const
    {
        fcl::CollisionObjectd query(std::make_shared<fcl::Sphered>(radius), translation(center));
        query.computeAABB();
        return !collides(*manager_, query);
    }

    bool CollisionWorld::capsuleFree(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const
    {
        const Eigen::Vector3d axis = b - a;
        const double length = axis.norm();
        if (length < 1e-12)
            return sphereFree(a, radius);
        Transform tf = translation(0.5 * (a + b));
        tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
        fcl::CollisionObjectd query(std::make_shared<fcl::Capsuled>(radius, length), tf);
        query.computeAABB();
        return !collides(*manager_, query);
    }

    double CollisionWorld::distance(const Eigen::Vector3d &point) const
    {
        if (objects_.empty())
            return std::numeric_limits<double>::infinity();
        // Unsigned distance only: Debian's FCL aborts on signed distance
        // against meshes, and inside an obstacle 0 is all a caller needs.
        fcl::CollisionObjectd query(std::make_shared<fcl::Sphered>(1e-9), translation(point));
        query.computeAABB();
        fcl::DefaultDistanceData<double> data;
        data.request.enable_signed_distance = false;
        manager_->distance(&query, &data, fcl::DefaultDistanceFunction);
        return std::max(0.0, data.result.min_distance);
    }
} // namespace ctopprm::scene
