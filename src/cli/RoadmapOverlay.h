#pragma once

#include <ctopprm/scene/RobotPosition.h>

#include <ompl/base/PlannerData.h>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace ctopprm::cli
{
    /// What a planner built, as the drawings show it under the paths: roadmap
    /// vertices coloured by cluster, its edges, the centroids and the cluster graph.
    struct RoadmapOverlay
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
        bool hasClusters{false}; ///< the planner's vertex tags are clusters (CTopPRM's)
    };

    /// The overlay of \p data, the robot's centre of each vertex by \p position.
    RoadmapOverlay roadmapOverlay(const ompl::base::PlannerData &data, const scene::RobotPosition &position);
} // namespace ctopprm::cli
