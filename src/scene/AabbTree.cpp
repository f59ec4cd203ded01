#include "scene/AabbTree.h"

#include <algorithm>
#include <numeric>

namespace ctopprm::scene
{
    AabbTree::AabbTree(const std::vector<AlignedBox> &boxes) : order_(boxes.size())
    {
        std::iota(order_.begin(), order_.end(), 0u);
        if (boxes.empty())
            return;
        nodes_.reserve(2 * boxes.size());
        nodes_.push_back({boxes.front(), 0, 0, 0});
        build(boxes, 0, 0, static_cast<std::uint32_t>(boxes.size()));
        nodeBoxes_.reserve(boxes.size());
        for (const auto i : order_)
            nodeBoxes_.push_back(boxes[i]);
    }

    void AabbTree::build(const std::vector<AlignedBox> &boxes, std::uint32_t node, std::uint32_t begin,
                         std::uint32_t end)
    {
        constexpr std::uint32_t leafSize = 4;
        AlignedBox all = boxes[order_[begin]];
        AlignedBox centres{all.center(), all.center()};
        for (std::uint32_t i = begin; i < end; ++i)
        {
            const auto &b = boxes[order_[i]];
            all.min = all.min.cwiseMin(b.min);
            all.max = all.max.cwiseMax(b.max);
            centres.min = centres.min.cwiseMin(b.center());
            centres.max = centres.max.cwiseMax(b.center());
        }
        nodes_[node] = {all, begin, end - begin, 0};
        if (end - begin <= leafSize)
            return;
        int axis = 0;
        centres.size().maxCoeff(&axis);
        const double half = 0.5 * all.size()[axis];
        auto split = static_cast<std::uint32_t>(
            std::stable_partition(order_.begin() + begin, order_.begin() + end,
                                  [&](std::uint32_t i) { return boxes[i].size()[axis] > half; }) -
            order_.begin());
        // Where most boxes are long (parallel walls staggered along the
        // axis), all are split at the median, or one node would list them all.
        if (2 * (split - begin) > end - begin)
            split = begin;
        if (end - split <= leafSize)
            return;
        // Each split halves the rest, so the depth stays far below the query's stack of 64.
        const std::uint32_t middle = split + (end - split) / 2;
        std::nth_element(
            order_.begin() + split, order_.begin() + middle, order_.begin() + end,
            [&](std::uint32_t x, std::uint32_t y) { return boxes[x].center()[axis] < boxes[y].center()[axis]; });
        const auto left = static_cast<std::uint32_t>(nodes_.size());
        nodes_.push_back({all, 0, 0, 0});
        nodes_.push_back({all, 0, 0, 0});
        nodes_[node].count = split - begin;
        nodes_[node].children = left;
        build(boxes, left, split, middle);
        build(boxes, left + 1, middle, end);
    }
} // namespace ctopprm::scene
