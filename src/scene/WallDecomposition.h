#pragma once

#include <ctopprm/scene/Scene.h>

#include <vector>

namespace ctopprm::scene
{
    /// A slab that spans \c extent across two axes, \c thickness along its
    /// \c axis, with rectangular holes through it (windows, doors).
    struct Wall
    {
        int axis{0}; ///< 0 = x, 1 = y, 2 = z: the thin direction
        double thicknessMin{};
        double thicknessMax{};
        /// Ranges along the two other axes, in increasing axis order.
        Eigen::Vector2d extentMin;
        Eigen::Vector2d extentMax;
        struct Hole
        {
            Eigen::Vector2d min;
            Eigen::Vector2d max;
        };
        std::vector<Hole> holes;
    };

    /// The solid part of \p wall as disjoint axis-aligned boxes.
    std::vector<AlignedBox> decomposeWall(const Wall &wall);

    /// The volume of hole \p index of \p wall (the hole's rectangle times the wall's thickness).
    AlignedBox holeVolume(const Wall &wall, std::size_t index);
} // namespace ctopprm::scene
