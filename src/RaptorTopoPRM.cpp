#include <ctopprm/RaptorTopoPRM.h>

#include "VisibilityRules.h"

namespace ctopprm
{
    RaptorTopoPRM::RaptorTopoPRM(const ompl::base::SpaceInformationPtr &si) : VisibilityRoadmapPlanner(si, "RAPTOR") {}

    bool RaptorTopoPRM::buildRoadmap(VisibilityGraph &graph, SeededSampler &sampler, double resolution,
                                     const ompl::base::PlannerTerminationCondition &ptc)
    {
        return growUntilConnected(
                   graph, sampler, settings_.samples - 2, settings_.samples, settings_.samplingAttempts,
                   [&](const ompl::base::State *q) { insertRaptorSample(graph, q, resolution, ptc); }, ptc)
            .has_value();
    }
} // namespace ctopprm
