#include "comparison/BlockingSpheres.h"

#include <algorithm>

namespace ctopprm
{
    std::vector<BlockedPath> findBlockedPaths(const Roadmap &roadmap,
                                              const std::function<double(const ompl::base::State *)> &clearance,
                                              unsigned int maxPaths, std::vector<bool> &blocked,
                                              const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto &si = roadmap.spaceInformation();
        std::vector<BlockedPath> found;
        while (found.size() < maxPaths && !ptc)
        {
            auto path = shortestPath(roadmap, roadmap.start(), roadmap.goal(), ptc, &blocked);
            if (!path || path->vertices.size() < 3)
            {
                if (path)
                    found.push_back({*path, std::nullopt});
                break;
            }
            const auto &v = path->vertices;
            const Vertex centre = *std::min_element(v.begin() + 1, v.end() - 1, [&](Vertex a, Vertex b) {
                return clearance(roadmap.state(a)) < clearance(roadmap.state(b));
            });
            const double radius = std::max(0.0, clearance(roadmap.state(centre)));
            for (Vertex u = 0; u < roadmap.vertexCount(); ++u)
                if (u != roadmap.start() && u != roadmap.goal() &&
                    si->distance(roadmap.state(u), roadmap.state(centre)) <= radius)
                    blocked[u] = true;
            blocked[centre] = true;
            found.push_back({std::move(*path), centre});
        }
        return found;
    }

    std::vector<RoadmapPath> splicePaths(const Roadmap &roadmap, const std::vector<BlockedPath> &found,
                                         const std::vector<bool> &blocked,
                                         const ompl::base::PlannerTerminationCondition &ptc)
    {
        std::vector<RoadmapPath> spliced;
        for (const auto &f : found)
        {
            if (ptc)
                break;
            if (!f.centre)
                continue;
            const auto &v = f.path.vertices;
            const Vertex centre = *f.centre;
            const auto at = std::find(v.begin() + 1, v.end() - 1, centre);
            if (at == v.end() - 1)
                continue;
            const Vertex next = *(at + 1);
            const auto head = shortestPath(roadmap, roadmap.start(), centre, ptc, &blocked);
            const auto tail = shortestPath(roadmap, next, roadmap.goal(), ptc, &blocked);
            if (!head || !tail)
                continue;
            RoadmapPath joined = *head;
            joined.vertices.insert(joined.vertices.end(), tail->vertices.begin(), tail->vertices.end());
            joined.length +=
                roadmap.spaceInformation()->distance(roadmap.state(centre), roadmap.state(next)) + tail->length;
            spliced.push_back(std::move(joined));
        }
        return spliced;
    }
} // namespace ctopprm
