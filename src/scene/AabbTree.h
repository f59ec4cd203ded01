#pragma once

#include <ctopprm/scene/Scene.h>

#include <cstdint>
#include <vector>

namespace ctopprm::scene
{
    /// A static bounding-volume hierarchy over axis-aligned boxes: the broad
    /// phase of the analytic collision back end. Built once (median splits
    /// along the widest axis of the centres), queried by box overlap. A box
    /// longer along a node's split axis than half the node stays in that
    /// node instead of a child, unless most of the node's boxes are: a floor
    /// or a long wall in a leaf would make the leaf's bounds, and every
    /// node's above it, span the world.
    class AabbTree
    {
    public:
        explicit AabbTree(const std::vector<AlignedBox> &boxes);

        /// Calls \p visit(index) for every box that overlaps \p query, until
        /// it returns false; returns false when it was stopped.
        template <typename Visit> bool visitOverlapping(const AlignedBox &query, Visit &&visit) const
        {
            if (nodes_.empty())
                return true;
            std::uint32_t stack[64];
            std::size_t top = 0;
            stack[top++] = 0;
            while (top > 0)
            {
                const Node &node = nodes_[stack[--top]];
                if (!node.bounds.overlaps(query))
                    continue;
                if (node.count > 0)
                {
                    for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                        if (nodeBoxes_[i].overlaps(query) && !visit(order_[i]))
                            return false;
                    if (node.children == 0)
                        continue;
                }
                stack[top++] = node.children;
                stack[top++] = node.children + 1;
            }
            return true;
        }

    private:
        struct Node
        {
            AlignedBox bounds;      ///< of the node's boxes and its children's
            std::uint32_t first;    ///< the node's first box, an index into order_
            std::uint32_t count;    ///< the node's own boxes, at least one in a leaf
            std::uint32_t children; ///< the first of two adjacent children; 0 (the root) in a leaf
        };

        /// Fills node \p node with boxes order_[begin, end), splitting it into two adjacent children.
        void build(const std::vector<AlignedBox> &boxes, std::uint32_t node, std::uint32_t begin, std::uint32_t end);

        std::vector<Node> nodes_;
        std::vector<std::uint32_t> order_;
        std::vector<AlignedBox> nodeBoxes_; ///< boxes[order_[i]] at i: a node's boxes side by side
    };
} // namespace ctopprm::scene
