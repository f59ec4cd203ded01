#pragma once

/// \file
/// Closed-form distances from a segment (a point when its ends coincide) to
/// the scene's primitive obstacles: the narrow phase of the analytic
/// collision back end. Each is 0 where the segment touches or enters the solid.

#include <ctopprm/scene/Scene.h>

#include <Eigen/Core>

namespace ctopprm::scene
{
    /// Distance from segment a-b to a (rotated) box: the squared distance
    /// along the segment is a convex piecewise quadratic in the segment
    /// parameter, minimised exactly on each of its at most seven pieces.
    double segmentDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Box &box);

    /// Distance from segment a-b to a solid vertical cylinder: in closed form
    /// when the segment stays within the cylinder's height (a planar robot)
    /// or is a point, otherwise by golden-section search of the convex
    /// distance along the segment, to 1e-12 of its length.
    double segmentDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Cylinder &cylinder);

    /// Distance from segment a-b to a solid sphere.
    double segmentDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Sphere &sphere);

    /// Whether segment a-b stays farther than \p radius from the box:
    /// segmentDistance(a, b, box) > radius, the same answer to the bit. Slab
    /// tests answer without the distance for a segment that misses the box
    /// grown by the radius (farther) or passes through a slab of the grown
    /// box's cross (nearer); the distance is asked only of one that passes
    /// an edge or a corner (a fifth of the building's box tests).
    bool segmentFarther(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Box &box, double radius);
    /// segmentDistance(a, b, cylinder) > radius, the same answer; the search
    /// beyond the cylinder's height stops as soon as it is known.
    bool segmentFarther(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Cylinder &cylinder, double radius);
    /// segmentDistance(a, b, sphere) > radius.
    bool segmentFarther(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Sphere &sphere, double radius);

    /// The axis-aligned bounds of a primitive.
    AlignedBox bounds(const Box &box);
    AlignedBox bounds(const Cylinder &cylinder);
    AlignedBox bounds(const Sphere &sphere);
    /// The bounds of a mesh's vertices; empty (min +infinity, max -infinity) without any.
    AlignedBox bounds(const Mesh &mesh);
} // namespace ctopprm::scene
