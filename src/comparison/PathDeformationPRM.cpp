#include <ctopprm/comparison/PathDeformationPRM.h>

#include "comparison/VisibilityRules.h"
#include "pipeline/SeededSampler.h"

#include <algorithm>

namespace ctopprm
{
    PathDeformationPRM::PathDeformationPRM(const ompl::base::SpaceInformationPtr &si)
        : VisibilityRoadmapPlanner(si, "P-D-PRM")
    {}

    bool PathDeformationPRM::growGraph(VisibilityGraph &graph, const SolveContext &context)
    {
        const unsigned int wanted = settings_.samples - 2;
        const auto used = growUntilConnected(
            graph, context.sampler, std::max(1u, wanted / 2), std::max(1u, wanted / 8), settings_.samplingAttempts,
            [&](const ompl::base::State *q) { insertVisibilitySample(graph, q); }, context.ptc);
        if (!used)
            return false;
        const auto &si = *graph.spaceInformation();
        ompl::base::State *q = si.allocState();
        auto budget = static_cast<unsigned long long>(wanted - std::min(wanted, *used)) * settings_.samplingAttempts;
        // Each draw is followed by an insertion far dearer than a question.
        PeriodicCheck stop(context.ptc, 1);
        for (unsigned int i = *used; i < wanted && sampleValid(context.sampler, si, q, budget, stop); ++i)
            insertUsefulCycleSample(graph, q, context.uvdResolution, context.ptc, context.statistics);
        si.freeState(q);
        return true;
    }
} // namespace ctopprm
