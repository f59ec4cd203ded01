#pragma once

#include "cli/PlanCommand.h"

#include <ctopprm/scene/Scene.h>

#include <string>
#include <utility>
#include <vector>

namespace ctopprm::cli
{
    /// What a planner built, drawn under the paths: roadmap vertices coloured
    /// by cluster, its edges, the centroids and the cluster graph.
    struct SvgOverlay
    {
        struct Vertex
        {
            Eigen::Vector3d point;
            int cluster; ///< -1 where the vertex is in no cluster (or the planner has none)
        };
        std::vector<Vertex> vertices;
        std::vector<std::pair<unsigned int, unsigned int>> edges;        ///< vertex indices
        std::vector<unsigned int> centroids;                             ///< vertex index per cluster
        std::vector<std::pair<unsigned int, unsigned int>> clusterEdges; ///< cluster ids
    };

    /// The scene top-down (obstacles shaded by height, gates outlined), with
    /// a side elevation (x-z) for 3D scenes, start, goal, every path in its
    /// own colour and a legend; \p layers chooses what of \p overlay and the paths is drawn.
    std::string renderSvg(const scene::Scene &scene, const scene::Query &query, const std::vector<PlannedPath> &paths,
                          const SvgOverlay &overlay, const SvgLayers &layers);
} // namespace ctopprm::cli
