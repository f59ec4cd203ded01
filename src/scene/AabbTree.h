#pragma once

#include <ctopprm/scene/Scene.h>

#include <array>
#include <cstdint>
#include <limits>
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
    ///
    /// Four-wide: a node lists its boxes and child nodes in blocks of four
    /// slots, their bounds side by side in single precision, rounded outward,
    /// so that one pass of comparisons without branches tests a block (box
    /// by box, the tests' branches cost the building's solves 5 % of their
    /// time; docs/benchmarks.md, "Session 24"). A box its block lets through
    /// is tested again in double precision, so exactly the boxes that
    /// overlap the query are visited.
    class AabbTree
    {
    public:
        explicit AabbTree(const std::vector<AlignedBox> &boxes);

        /// Calls \p visit(index) for every box that overlaps \p query, until
        /// it returns false; returns false when it was stopped. A coordinate
        /// that is not a number overlaps on its axis, as in
        /// AlignedBox::overlaps, so such a query reaches the exact tests.
        template <typename Visit> bool visitOverlapping(const AlignedBox &query, Visit &&visit) const
        {
            if (blocks_.empty())
                return true;
            const Bounds bounds(query);
            // A node has at most four child nodes and the tree at most
            // maxDepth levels (AabbTree.cpp), so the stack never holds more.
            std::uint32_t stack[3 * maxDepth + 1];
            std::size_t top = 0;
            stack[top++] = 0;
            while (top > 0)
            {
                for (std::uint32_t b = stack[--top];; ++b)
                {
                    const Block &block = blocks_[b];
                    const unsigned hits = block.overlapping(bounds);
                    for (int s = 0; s < width; ++s)
                    {
                        if ((hits >> s & 1u) == 0)
                            continue;
                        const std::int32_t slot = block.slot[s];
                        if (slot >= 0)
                            stack[top++] = static_cast<std::uint32_t>(slot);
                        else if (const auto i = static_cast<std::uint32_t>(~slot);
                                 boxes_[i].overlaps(query) && !visit(i))
                            return false;
                    }
                    if (!block.continued)
                        break;
                }
            }
            return true;
        }

    private:
        static constexpr int width = 4;
        /// The deepest tree the build makes: each split halves a node's
        /// boxes, so 2^31 boxes (the most a slot can name) make at most 33 levels.
        static constexpr std::size_t maxDepth = 33;

        /// Four floats, one a slot, compared in one instruction where the
        /// machine has vectors (GCC's and Clang's vector extension; the
        /// compiler splits it into scalars where it has none).
        using Lanes = float __attribute__((vector_size(4 * sizeof(float))));
        using LaneMask = std::int32_t __attribute__((vector_size(4 * sizeof(std::int32_t))));

        /// A query box in single precision, each coordinate in every lane.
        /// Rounded to nearest, not outward: rounding is monotone, so a
        /// coordinate no less than a slot's bound (itself a float, rounded
        /// outward) rounds to no less than it, and the test stays
        /// conservative for a few instructions (rounded outward with
        /// nextafter, the queries cost the poles 1,006.9 million
        /// instructions against 938.0).
        struct Bounds
        {
            std::array<Lanes, 3> min;
            std::array<Lanes, 3> max;

            explicit Bounds(const AlignedBox &box)
            {
                for (int a = 0; a < 3; ++a)
                {
                    min[a] = broadcast(box.min[a]);
                    max[a] = broadcast(box.max[a]);
                }
            }

            /// \p x to nearest in every lane, clamped first: a double beyond
            /// the floats' range has no float to convert to. A NaN fails
            /// both comparisons and stays one.
            static Lanes broadcast(double x)
            {
                constexpr double largest = std::numeric_limits<float>::max();
                const double above = x < -largest ? -largest : x;
                const auto f = static_cast<float>(above > largest ? largest : above);
                return Lanes{f, f, f, f};
            }
        };

        /// Up to four slots of a node: a box (~index, negative) or a child
        /// node (its first block), with their bounds axis by axis.
        struct Block
        {
            std::array<Lanes, 3> min; ///< the slots' bounds in single precision, rounded outward
            std::array<Lanes, 3> max;
            std::array<std::int32_t, width> slot;
            std::uint32_t count; ///< slots in use
            bool continued;      ///< the node's next block follows this one

            /// The slots whose bounds overlap \p query, as bits. The test
            /// is the negation of "apart", as AlignedBox::overlaps, so that
            /// a coordinate that is not a number overlaps every slot on its axis.
            unsigned overlapping(const Bounds &query) const
            {
                const LaneMask apart = (min[0] > query.max[0]) | (max[0] < query.min[0]) | (min[1] > query.max[1]) |
                                       (max[1] < query.min[1]) | (min[2] > query.max[2]) | (max[2] < query.min[2]);
                // A slot's bit where it is not apart (a lane is all ones or all zeros).
                const LaneMask bits = ~apart & LaneMask{1, 2, 4, 8};
                const auto hits = static_cast<unsigned>(bits[0] | bits[1] | bits[2] | bits[3]);
                return hits & ((1u << count) - 1u);
            }
        };

        struct Builder;

        std::vector<Block> blocks_;
        std::vector<AlignedBox> boxes_;
    };
} // namespace ctopprm::scene
