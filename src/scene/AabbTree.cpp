#include "scene/AabbTree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ctopprm::scene
{
    namespace
    {
        constexpr float floatInfinity = std::numeric_limits<float>::infinity();

        /// The largest float no greater than \p x (-infinity below the floats' range).
        float roundedDown(double x)
        {
            if (x < -std::numeric_limits<float>::max())
                return -floatInfinity;
            if (x > std::numeric_limits<float>::max())
                return std::numeric_limits<float>::max();
            const auto f = static_cast<float>(x);
            return f > x ? std::nextafter(f, -floatInfinity) : f;
        }

        /// The smallest float no less than \p x (+infinity above the floats' range).
        float roundedUp(double x)
        {
            return -roundedDown(-x);
        }

        /// The binary hierarchy the four-wide one is made from.
        class BinaryTree
        {
            const std::vector<AlignedBox> &boxes_;

        public:
            struct Node
            {
                AlignedBox bounds;      ///< of the node's boxes and its children's
                std::uint32_t first;    ///< the node's first box, an index into order
                std::uint32_t count;    ///< the node's own boxes, at least one in a leaf
                std::uint32_t children; ///< the first of two adjacent children; 0 (the root) in a leaf
            };

            explicit BinaryTree(const std::vector<AlignedBox> &boxes) : boxes_(boxes), order(boxes.size())
            {
                std::iota(order.begin(), order.end(), 0u);
                nodes.reserve(2 * boxes.size());
                nodes.push_back({boxes.front(), 0, 0, 0});
                build(0, 0, static_cast<std::uint32_t>(boxes.size()));
            }

            std::vector<Node> nodes;
            std::vector<std::uint32_t> order;

        private:
            /// Fills node \p node with boxes order[begin, end), splitting it into two adjacent children.
            void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end)
            {
                constexpr std::uint32_t leafSize = 4;
                AlignedBox all = boxes_[order[begin]];
                AlignedBox centres{all.center(), all.center()};
                for (std::uint32_t i = begin; i < end; ++i)
                {
                    const auto &b = boxes_[order[i]];
                    all.min = all.min.cwiseMin(b.min);
                    all.max = all.max.cwiseMax(b.max);
                    centres.min = centres.min.cwiseMin(b.center());
                    centres.max = centres.max.cwiseMax(b.center());
                }
                nodes[node] = {all, begin, end - begin, 0};
                if (end - begin <= leafSize)
                    return;
                int axis = 0;
                centres.size().maxCoeff(&axis);
                const double half = 0.5 * all.size()[axis];
                auto split = static_cast<std::uint32_t>(
                    std::stable_partition(order.begin() + begin, order.begin() + end,
                                          [&](std::uint32_t i) { return boxes_[i].size()[axis] > half; }) -
                    order.begin());
                // Where most boxes are long (parallel walls staggered along the
                // axis), all are split at the median, or one node would list them all.
                if (2 * (split - begin) > end - begin)
                    split = begin;
                if (end - split <= leafSize)
                    return;
                // Each split halves the rest, so the depth stays within AabbTree::maxDepth.
                const std::uint32_t middle = split + (end - split) / 2;
                std::nth_element(order.begin() + split, order.begin() + middle, order.begin() + end,
                                 [&](std::uint32_t x, std::uint32_t y) {
                                     return boxes_[x].center()[axis] < boxes_[y].center()[axis];
                                 });
                const auto left = static_cast<std::uint32_t>(nodes.size());
                nodes.push_back({all, 0, 0, 0});
                nodes.push_back({all, 0, 0, 0});
                nodes[node].count = split - begin;
                nodes[node].children = left;
                build(left, split, middle);
                build(left + 1, middle, end);
            }
        };

        /// A slot of a four-wide node before it is written: a box or a node of the binary tree.
        struct Item
        {
            bool isNode;
            std::uint32_t index;
            AlignedBox bounds;
        };

        double halfSurface(const AlignedBox &box)
        {
            const Eigen::Vector3d d = box.size();
            return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
        }
    } // namespace

    /// Writes the four-wide nodes of a binary tree, each node's blocks side by side.
    struct AabbTree::Builder
    {
        const BinaryTree &tree;
        const std::vector<AlignedBox> &boxes;
        std::vector<Block> &blocks;

        /// Writes binary node \p n and what lies below it; returns its first block.
        std::uint32_t write(std::uint32_t n)
        {
            std::vector<Item> items;
            gather(n, items);
            // A child's slots take its place while the node stays one block,
            // the widest child first: a level fewer to descend, never more.
            for (;;)
            {
                std::size_t widest = items.size();
                for (std::size_t k = 0; k < items.size(); ++k)
                {
                    if (!items[k].isNode)
                        continue;
                    const auto &child = tree.nodes[items[k].index];
                    const std::size_t slots = child.count + (child.children != 0 ? 2 : 0);
                    if (items.size() - 1 + slots <= width &&
                        (widest == items.size() || halfSurface(items[k].bounds) > halfSurface(items[widest].bounds)))
                        widest = k;
                }
                if (widest == items.size())
                    break;
                const std::uint32_t child = items[widest].index;
                items.erase(items.begin() + static_cast<std::ptrdiff_t>(widest));
                gather(child, items);
            }
            const auto first = static_cast<std::uint32_t>(blocks.size());
            const std::size_t blockCount = (items.size() + width - 1) / width;
            Block empty{};
            for (int a = 0; a < 3; ++a)
            {
                empty.min[a] = Lanes{} + floatInfinity;
                empty.max[a] = Lanes{} - floatInfinity;
            }
            empty.slot.fill(0);
            blocks.resize(first + blockCount, empty);
            for (std::size_t k = 0; k < items.size(); ++k)
            {
                // Writing a child appends blocks: the slot's block is found after it.
                const std::int32_t slot = items[k].isNode ? static_cast<std::int32_t>(write(items[k].index))
                                                          : ~static_cast<std::int32_t>(items[k].index);
                Block &block = blocks[first + k / width];
                const auto s = k % width;
                const AlignedBox &bounds = items[k].bounds;
                for (int a = 0; a < 3; ++a)
                {
                    block.min[a][s] = roundedDown(bounds.min[a]);
                    block.max[a][s] = roundedUp(bounds.max[a]);
                }
                block.slot[s] = slot;
                block.count = static_cast<std::uint32_t>(s + 1);
                block.continued = k / width + 1 < blockCount;
            }
            return first;
        }

        /// Appends binary node \p n's own boxes and its children to \p items.
        void gather(std::uint32_t n, std::vector<Item> &items) const
        {
            const auto &node = tree.nodes[n];
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                items.push_back({false, tree.order[i], boxes[tree.order[i]]});
            if (node.children != 0)
                for (const std::uint32_t c : {node.children, node.children + 1})
                    items.push_back({true, c, tree.nodes[c].bounds});
        }
    };

    AabbTree::AabbTree(const std::vector<AlignedBox> &boxes) : boxes_(boxes)
    {
        if (boxes.empty())
            return;
        const BinaryTree tree(boxes);
        Builder{tree, boxes, blocks_}.write(0);
    }
} // namespace ctopprm::scene
