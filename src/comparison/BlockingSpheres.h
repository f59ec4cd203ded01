#pragma once

#include "pipeline/Roadmap.h"

#include <functional>
#include <optional>

namespace ctopprm
{
    /// A path found by the blocking-spheres search and the vertex whose
    /// sphere was then blocked: none when the path had no interior vertex.
    struct BlockedPath
    {
        RoadmapPath path;
        std::optional<Vertex> centre;
    };

    /// The search of Penicka and Scaramuzza (RA-L 2022): up to \p maxPaths
    /// times, take the shortest start-goal path avoiding \p blocked, find its
    /// interior vertex of least \p clearance c, and block every vertex within
    /// c of it (the blocking sphere: the free room around the path's
    /// narrowest point). Stops when no path is left, when a path has no
    /// interior vertex, or when \p ptc fires.
    std::vector<BlockedPath> findBlockedPaths(const Roadmap &roadmap,
                                              const std::function<double(const ompl::base::State *)> &clearance,
                                              unsigned int maxPaths, std::vector<bool> &blocked,
                                              const ompl::base::PlannerTerminationCondition &ptc);

    /// The one-level recursion: for each found path and its blocked vertex
    /// b followed by n, the shortest path from the start to b, the edge b-n,
    /// and the shortest path from n to the goal, all avoiding the blocked
    /// spheres (b and n excepted); the splices that exist.
    std::vector<RoadmapPath> splicePaths(const Roadmap &roadmap, const std::vector<BlockedPath> &found,
                                         const std::vector<bool> &blocked,
                                         const ompl::base::PlannerTerminationCondition &ptc);
} // namespace ctopprm
