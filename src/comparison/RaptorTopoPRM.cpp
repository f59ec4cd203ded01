#include <ctopprm/comparison/RaptorTopoPRM.h>

#include "comparison/VisibilityRules.h"

namespace ctopprm
{
    RaptorTopoPRM::RaptorTopoPRM(const ompl::base::SpaceInformationPtr &si) : VisibilityRoadmapPlanner(si, "RAPTOR") {}

    bool RaptorTopoPRM::growGraph(VisibilityGraph &graph, const SolveContext &context)
    {
        return growUntilConnected(
                   graph, context.sampler, settings_.samples - 2, settings_.samples, settings_.samplingAttempts,
                   [&](const ompl::base::State *q) {
                       insertRaptorSample(graph, q, context.uvdResolution, context.ptc, context.statistics);
                   },
                   context.ptc)
            .has_value();
    }
} // namespace ctopprm
