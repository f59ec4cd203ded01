#include <ctopprm/PathDeformationPRM.h>

#include "SeededSampler.h"
#include "VisibilityRules.h"

#include <algorithm>

namespace ctopprm
{
    PathDeformationPRM::PathDeformationPRM(const ompl::base::SpaceInformationPtr &si)
        : VisibilityRoadmapPlanner(si, "P-D-PRM")
    {}

    bool PathDeformationPRM::buildRoadmap(VisibilityGraph &graph, SeededSampler &sampler, double resolution,
                                          const ompl::base::PlannerTerminationCondition &ptc)
    {
        const unsigned int wanted = settings_.samples - 2;
        const auto used = growUntilConnected(
            graph, sampler, std::max(1u, wanted / 2), std::max(1u, wanted / 8), settings_.samplingAttempts,
            [&](const ompl::base::State *q) { insertVisibilitySample(graph, q); }, ptc);
        if (!used)
            return false;
        const auto &si = *graph.spaceInformation();
        ompl::base::State *q = si.allocState();
        auto budget = static_cast<unsigned long long>(wanted - std::min(wanted, *used)) * settings_.samplingAttempts;
        for (unsigned int i = *used; i < wanted && sampleValid(sampler, si, q, budget, ptc); ++i)
            insertUsefulCycleSample(graph, q, resolution, ptc);
        si.freeState(q);
        return true;
    }
} // namespace ctopprm
