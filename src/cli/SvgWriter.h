#pragma once

#include "cli/PlanCommand.h"
#include "cli/RoadmapOverlay.h"

#include <ctopprm/scene/Scene.h>

#include <string>
#include <utility>
#include <vector>

namespace ctopprm::cli
{
    /// The scene top-down (obstacles shaded by height, gates outlined), with
    /// a side elevation (x-z) for 3D scenes, start, goal, every path in its
    /// own colour and a legend; \p layers chooses what of \p overlay and the paths is drawn.
    std::string renderSvg(const scene::Scene &scene, const scene::Query &query, const std::vector<PlannedPath> &paths,
                          const RoadmapOverlay &overlay, const SvgLayers &layers);
} // namespace ctopprm::cli
