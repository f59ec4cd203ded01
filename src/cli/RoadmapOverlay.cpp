#include "cli/RoadmapOverlay.h"

#include <ctopprm/PlannerDataProperties.h>

namespace ctopprm::cli
{
    RoadmapOverlay roadmapOverlay(const ompl::base::PlannerData &data, const scene::RobotPosition &position)
    {
        RoadmapOverlay overlay;
        // Only CTopPRM's tags are clusters; a guard or blocked flag is no colour.
        const auto tag = data.properties.find(property::vertexTag);
        overlay.hasClusters = tag != data.properties.end() && tag->second == property::vertexTagCluster;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            const auto &v = data.getVertex(i);
            overlay.vertices.push_back({position(v.getState()), overlay.hasClusters ? v.getTag() : -1});
        }
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            std::vector<unsigned int> out;
            data.getEdges(i, out);
            for (unsigned int j : out)
                if (i < j || !data.edgeExists(j, i))
                    overlay.edges.emplace_back(i, j);
        }
        overlay.centroids = parseIndexList(data.properties, property::centroidVertices);
        const auto clusterEdges = parseIndexList(data.properties, property::clusterGraphEdges);
        for (std::size_t i = 0; i + 1 < clusterEdges.size(); i += 2)
            overlay.clusterEdges.emplace_back(clusterEdges[i], clusterEdges[i + 1]);
        return overlay;
    }
} // namespace ctopprm::cli
