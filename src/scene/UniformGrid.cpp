#include "scene/UniformGrid.h"

#include <algorithm>
#include <cmath>

namespace ctopprm::scene
{
    UniformGrid::UniformGrid(const std::vector<AlignedBox> &boxes, double cellsPerBox, std::size_t maxCells)
        : boxes_(boxes)
    {
        if (boxes_.empty())
            return;
        bounds_ = boxes_.front();
        for (const auto &b : boxes_)
        {
            bounds_.min = bounds_.min.cwiseMin(b.min);
            bounds_.max = bounds_.max.cwiseMax(b.max);
        }
        // Cubic cells, about cellsPerBox per box over the bounds' volume; a
        // flat world (boxes in one plane) is measured by its other sides.
        const Eigen::Vector3d size = bounds_.size();
        const double largest = std::max(size.maxCoeff(), 1e-9);
        const double wanted =
            std::max(1.0, std::min(cellsPerBox * static_cast<double>(boxes_.size()), static_cast<double>(maxCells)));
        double volume = 1.0;
        int axes = 0;
        for (int a = 0; a < 3; ++a)
            if (size[a] > 1e-6 * largest)
            {
                volume *= size[a];
                ++axes;
            }
        cellSize_ = std::max(std::pow(volume / wanted, 1.0 / std::max(axes, 1)), 1e-9 * largest);
        auto forEachCell = [&](const AlignedBox &b, auto &&f) {
            const auto lo = cellOf(b.min);
            const auto hi = cellOf(b.max);
            for (int z = lo[2]; z <= hi[2]; ++z)
                for (int y = lo[1]; y <= hi[1]; ++y)
                    for (int x = lo[0]; x <= hi[0]; ++x)
                        f(index({x, y, z}));
        };
        // Larger cells until there are at most maxCells and their lists hold
        // at most maxItems entries (a box as large as the world is listed in
        // every cell).
        const std::size_t maxItems = std::max<std::size_t>(std::size_t{1} << 22, 4 * boxes_.size());
        std::vector<std::uint32_t> counts;
        for (;;)
        {
            inverseCellSize_ = 1.0 / cellSize_;
            for (int a = 0; a < 3; ++a)
                cells_[a] = std::max(1, static_cast<int>(std::ceil(size[a] / cellSize_)));
            const double cellCount = static_cast<double>(cells_[0]) * cells_[1] * cells_[2];
            if (cellCount <= static_cast<double>(maxCells))
            {
                double total = 0.0;
                for (const auto &b : boxes_)
                {
                    const auto lo = cellOf(b.min);
                    const auto hi = cellOf(b.max);
                    total += static_cast<double>(hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
                }
                if (total <= static_cast<double>(maxItems))
                {
                    counts.assign(static_cast<std::size_t>(cellCount) + 1, 0);
                    break;
                }
            }
            cellSize_ *= 1.5;
        }
        for (const auto &b : boxes_)
            forEachCell(b, [&](std::size_t c) { ++counts[c + 1]; });
        for (std::size_t c = 0; c + 1 < counts.size(); ++c)
            counts[c + 1] += counts[c];
        start_ = counts;
        items_.resize(start_.back());
        for (std::uint32_t i = 0; i < boxes_.size(); ++i)
            forEachCell(boxes_[i], [&](std::size_t c) { items_[counts[c]++] = i; });
    }
} // namespace ctopprm::scene
