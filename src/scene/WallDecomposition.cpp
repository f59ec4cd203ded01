#include "scene/WallDecomposition.h"

#include <algorithm>

namespace ctopprm::scene
{
    namespace
    {
        // The two axes a wall spans, in increasing order.
        std::array<int, 2> spanAxes(int axis)
        {
            return axis == 0   ? std::array<int, 2>{1, 2}
                   : axis == 1 ? std::array<int, 2>{0, 2}
                               : std::array<int, 2>{0, 1};
        }

        AlignedBox lift(const Wall &wall, const Eigen::Vector2d &lo, const Eigen::Vector2d &hi)
        {
            const auto span = spanAxes(wall.axis);
            AlignedBox box;
            box.min[wall.axis] = wall.thicknessMin;
            box.max[wall.axis] = wall.thicknessMax;
            for (int i = 0; i < 2; ++i)
            {
                box.min[span[i]] = lo[i];
                box.max[span[i]] = hi[i];
            }
            return box;
        }

        std::vector<double> cuts(const Wall &wall, int i)
        {
            std::vector<double> c{wall.extentMin[i], wall.extentMax[i]};
            for (const auto &h : wall.holes)
                for (double v : {h.min[i], h.max[i]})
                    c.push_back(std::clamp(v, wall.extentMin[i], wall.extentMax[i]));
            std::sort(c.begin(), c.end());
            c.erase(std::unique(c.begin(), c.end()), c.end());
            return c;
        }
    } // namespace

    std::vector<AlignedBox> decomposeWall(const Wall &wall)
    {
        // A grid through every hole edge; a cell is solid unless a hole covers
        // it. Solid cells of one column are merged so a wall with h holes
        // gives O(h^2) boxes rather than one per cell.
        const auto u = cuts(wall, 0);
        const auto v = cuts(wall, 1);
        auto solid = [&](std::size_t i, std::size_t j) {
            const Eigen::Vector2d mid(0.5 * (u[i] + u[i + 1]), 0.5 * (v[j] + v[j + 1]));
            return std::none_of(wall.holes.begin(), wall.holes.end(), [&](const Wall::Hole &h) {
                return (mid.array() > h.min.array()).all() && (mid.array() < h.max.array()).all();
            });
        };
        std::vector<AlignedBox> boxes;
        for (std::size_t i = 0; i + 1 < u.size(); ++i)
        {
            std::size_t j = 0;
            while (j + 1 < v.size())
            {
                if (!solid(i, j))
                {
                    ++j;
                    continue;
                }
                std::size_t end = j + 1;
                while (end + 1 < v.size() && solid(i, end))
                    ++end;
                boxes.push_back(lift(wall, {u[i], v[j]}, {u[i + 1], v[end]}));
                j = end;
            }
        }
        return boxes;
    }

    AlignedBox holeVolume(const Wall &wall, std::size_t index)
    {
        const auto &h = wall.holes.at(index);
        return lift(wall, h.min, h.max);
    }
} // namespace ctopprm::scene
