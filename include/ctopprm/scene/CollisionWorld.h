#pragma once

/// \file
/// The scene's obstacles as a collision world, queried with spheres and
/// capsules (a sphere swept along a segment): boxes, cylinders and spheres
/// by closed-form distances behind a bounding-volume hierarchy, meshes by FCL.

#include <ctopprm/scene/Scene.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace fcl
{
    template <typename S> class CollisionObject;
    template <typename S> class BroadPhaseCollisionManager;
} // namespace fcl

namespace ctopprm::scene
{
    class PrimitiveWorld;

    /// Which code answers the queries about boxes, cylinders and spheres.
    enum class CollisionBackend
    {
        Analytic, ///< closed-form distances (PrimitiveWorld), FCL for meshes only
        Fcl       ///< FCL for every obstacle: the reference of the differential test
    };

    class CollisionWorld
    {
    public:
        /// Builds the world of every obstacle; every Obstacle alternative is
        /// supported. A watertight mesh (every edge shared by two triangles) is
        /// solid: a point inside it is in collision even where no triangle is
        /// near, which FCL's surface model alone would call free.
        explicit CollisionWorld(const std::vector<Obstacle> &obstacles,
                                CollisionBackend backend = CollisionBackend::Analytic);
        ~CollisionWorld();
        CollisionWorld(const CollisionWorld &) = delete;
        CollisionWorld &operator=(const CollisionWorld &) = delete;

        /// True when a sphere of \p radius at \p center touches no obstacle.
        bool sphereFree(const Eigen::Vector3d &center, double radius) const;

        /// True when a sphere of \p radius moving from \p a to \p b touches no
        /// obstacle: one query of the swept volume, a capsule.
        bool capsuleFree(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const;

        /// True only when a sphere of \p radius anywhere in the convex hull of
        /// \p points (1 to 4 of them) touches no obstacle, so that it moves
        /// freely between any two points of the hull. False means "not shown":
        /// the hull may touch an obstacle, a certificate may not have settled,
        /// or the world holds meshes or answers by FCL (no certificates).
        bool hullFree(const Eigen::Vector3d *points, std::size_t count, double radius) const;

        /// Distance from \p point to the nearest obstacle, 0 inside one,
        /// +infinity in an empty world.
        double distance(const Eigen::Vector3d &point) const;

        std::size_t obstacleCount() const;

        /// True when \p point is inside a watertight mesh.
        bool insideSolidMesh(const Eigen::Vector3d &point) const;

    private:
        struct SolidMesh
        {
            AlignedBox bounds;
            std::vector<std::array<Eigen::Vector3d, 3>> triangles;
        };
        std::vector<SolidMesh> solids_;
        std::unique_ptr<PrimitiveWorld> primitives_; ///< empty with CollisionBackend::Fcl
        std::vector<std::unique_ptr<fcl::CollisionObject<double>>> objects_;
        std::unique_ptr<fcl::BroadPhaseCollisionManager<double>> manager_;
    };
} // namespace ctopprm::scene
