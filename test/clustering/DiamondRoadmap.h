#pragma once

// A four-vertex roadmap round the block world's block, for the stages that
// work on clusters: the way above is a little shorter than the way below.

#include "TestWorlds.h"
#include "pipeline/Roadmap.h"

#include <memory>

namespace ctopprm::test
{
    //  y
    //  6 +------------------------------+
    //    |            A                 |    S (0.5, 3)   G (9.5, 3)
    //  4 |        +-------------+       |    A (4.8, 5.5) B (4.8, 0.4)
    //    S        |      X      |       G    edges S-A, A-G, S-B, B-G
    //  2 |        +-------------+       |
    //    |            B                 |    A and B are nearer to S, so
    //  0 +------------------------------+    clusters from S and G meet on
    //    0        3             7      10    the edges A-G and B-G
    struct DiamondRoadmap
    {
        static constexpr Vertex a = 2;
        static constexpr Vertex b = 3;

        ompl::base::SpaceInformationPtr si = planarWorld(10, 6, {{3, 2, 7, 4}}, 0.02);
        std::unique_ptr<Roadmap> roadmap;

        DiamondRoadmap()
        {
            const auto ends = polyline(si, {{0.5, 3}, {9.5, 3}, {4.8, 5.5}, {4.8, 0.4}});
            roadmap = std::make_unique<Roadmap>(si, ends.getState(0), ends.getState(1));
            roadmap->addVertex(ends.getState(2));
            roadmap->addVertex(ends.getState(3));
            for (const auto &[u, v] : {std::pair{roadmap->start(), a}, std::pair{a, roadmap->goal()},
                                       std::pair{roadmap->start(), b}, std::pair{b, roadmap->goal()}})
                roadmap->addEdge(u, v);
        }
    };
} // namespace ctopprm::test
