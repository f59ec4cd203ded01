#pragma once

/// \file
/// Certificates that the convex hull of a few points stays farther than a
/// radius from a primitive obstacle: the narrow phase of
/// PrimitiveWorld::hullFree(). A sphere of that radius then moves freely
/// between any two points of the hull, so one certificate stands for every
/// motion of a fan or a band of chords.

#include <ctopprm/scene/Scene.h>

#include <Eigen/Core>

#include <cstddef>

namespace ctopprm::scene
{
    /// The most points hullFarther() takes: a tetrahedron's.
    inline constexpr std::size_t maxHullPoints = 4;

    /// True only when the convex hull of \p points (1 to maxHullPoints of
    /// them) is farther than \p radius from \p shape. GJK's lower bound
    /// (the support point opposite its current closest point) must exceed
    /// the radius; false when the hull comes within the radius, and also when
    /// the iterations run out first (false is "not shown", never unsafe). A
    /// cylinder is bounded by the capsule round its axis, so near its flat
    /// ends the certificate is short of the true distance by up to its radius.
    bool hullFarther(const Eigen::Vector3d *points, std::size_t count, const Box &shape, double radius);
    bool hullFarther(const Eigen::Vector3d *points, std::size_t count, const Cylinder &shape, double radius);
    bool hullFarther(const Eigen::Vector3d *points, std::size_t count, const Sphere &shape, double radius);
} // namespace ctopprm::scene
