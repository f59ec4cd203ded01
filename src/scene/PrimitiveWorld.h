#pragma once

#include "scene/AabbTree.h"
#include "scene/UniformGrid.h"

#include <ctopprm/scene/Scene.h>

#include <Eigen/Core>

#include <variant>
#include <vector>

namespace ctopprm::scene
{
    /// The analytic collision back end: boxes, cylinders and spheres behind
    /// a uniform grid (states: a query that meets at most eight of its cells)
    /// and a bounding-volume hierarchy (motions and larger spheres), queried
    /// with the closed-form distances of PrimitiveDistance.h. Meshes are not primitives (CollisionWorld keeps
    /// them in FCL).
    class PrimitiveWorld
    {
    public:
        using Primitive = std::variant<Box, Cylinder, Sphere>;

        explicit PrimitiveWorld(std::vector<Primitive> primitives);

        /// True when a sphere of \p radius moving from \p a to \p b (a point
        /// when they coincide) stays farther than \p radius from every primitive.
        bool free(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const;

        /// True only when the convex hull of \p points (1 to maxHullPoints)
        /// stays farther than \p radius from every primitive: then so does
        /// every segment between two of its points (false may also mean that
        /// a primitive's certificate did not settle; HullDistance.h).
        bool hullFree(const Eigen::Vector3d *points, std::size_t count, double radius) const;

        /// Distance from \p point to the nearest primitive, 0 inside one,
        /// +infinity when there is none.
        double distance(const Eigen::Vector3d &point) const;

        std::size_t size() const { return primitives_.size(); }

    private:
        static std::vector<AlignedBox> boundsOf(const std::vector<Primitive> &primitives);
        /// free() of a state and of a motion, in functions of their own:
        /// each inlines a descent of the tree, and in one function the two
        /// cost a state's check 2 ns of 40 and a motion's 8 of 56 (building,
        /// ctopprm_stage_benchmarks).
        bool pointFree(const Eigen::Vector3d &point, double radius) const;
        bool segmentFree(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const;

        std::vector<Primitive> primitives_;
        std::vector<AlignedBox> bounds_; ///< of each primitive
        UniformGrid grid_;               ///< over bounds_, for the states
        AabbTree tree_;                  ///< over bounds_, for the others
    };
} // namespace ctopprm::scene
