#pragma once

#include "cli/PlanCommand.h"
#include "cli/RoadmapOverlay.h"

#include <ctopprm/scene/Scene.h>

#include <string>
#include <vector>

namespace ctopprm::cli
{
    /// three.js and its orbit controls, as the page inlines them.
    struct ThreeJs
    {
        std::string library;
        std::string orbitControls;
    };

    /// Reads three.js from Debian's libjs-three (the folder is fixed at
    /// configure time, CTOPPRM_THREE_JS_DIR). Throws std::invalid_argument
    /// naming the missing file.
    ThreeJs loadThreeJs();

    /// One self-contained interactive page: the obstacles translucent, the
    /// plane of a planar scene, start, goal, every path as a tube in its own
    /// colour with a legend (length, gate label), and layers for the
    /// roadmap, the clusters and the cluster graph of \p overlay (no cluster
    /// layers when the planner has no clusters); orbit, pan, zoom and
    /// buttons for the top, front and side views. Nothing is fetched.
    std::string renderHtml(const scene::Scene &scene, const scene::Query &query, const std::vector<PlannedPath> &paths,
                           const RoadmapOverlay &overlay, const ThreeJs &three);
} // namespace ctopprm::cli
