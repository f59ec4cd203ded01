#include "comparison/VisibilityRules.h"

#include "pipeline/Deformation.h"
#include "pipeline/SeededSampler.h"

#include <boost/graph/connected_components.hpp>

#include <limits>

namespace ctopprm
{
    Insertion insertRaptorSample(VisibilityGraph &graph, const ompl::base::State *q, double uvdResolution,
                                 const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &statistics)
    {
        const auto seen = graph.visibleGuards(q, 3);
        if (seen.empty())
        {
            graph.addGuard(q);
            return Insertion::Guard;
        }
        if (seen.size() != 2)
            return Insertion::Dropped;
        const auto candidate = graph.detour(seen[0], q, seen[1]);
        for (const auto c : graph.commonConnectors(seen[0], seen[1]))
        {
            const auto existing = graph.detour(seen[0], graph.state(c), seen[1]);
            const auto deformable = uvdDeformable(candidate, existing, uvdResolution, ptc);
            statistics.add(Statistic::uvdChecks, 1);
            if (!deformable)
                return Insertion::Dropped;
            if (!*deformable)
                continue;
            if (candidate.length() >= existing.length())
                return Insertion::Dropped;
            graph.moveConnector(c, q);
            return Insertion::Replaced;
        }
        graph.addConnector(q, {seen[0], seen[1]});
        return Insertion::Connector;
    }

    Insertion insertVisibilitySample(VisibilityGraph &graph, const ompl::base::State *q)
    {
        const auto &g = graph.graph();
        std::vector<int> component(boost::num_vertices(g));
        boost::connected_components(g, component.data());
        // One visible guard per component, the first in index order.
        std::vector<VisibilityGraph::Vertex> link;
        std::vector<int> linked;
        for (const auto guard : graph.visibleGuards(q, std::numeric_limits<std::size_t>::max()))
            if (std::find(linked.begin(), linked.end(), component[guard]) == linked.end())
            {
                linked.push_back(component[guard]);
                link.push_back(guard);
            }
        if (link.empty())
        {
            graph.addGuard(q);
            return Insertion::Guard;
        }
        if (link.size() == 1)
            return Insertion::Dropped;
        graph.addConnector(q, link);
        return Insertion::Connector;
    }

    Insertion insertUsefulCycleSample(VisibilityGraph &graph, const ompl::base::State *q, double uvdResolution,
                                      const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &statistics)
    {
        const auto seen = graph.visibleGuards(q, std::numeric_limits<std::size_t>::max());
        for (std::size_t i = 0; i < seen.size(); ++i)
            for (std::size_t j = i + 1; j < seen.size(); ++j)
            {
                if (ptc)
                    return Insertion::Dropped;
                const auto candidate = graph.detour(seen[i], q, seen[j]);
                bool useful = true;
                for (const auto c : graph.commonConnectors(seen[i], seen[j]))
                {
                    const auto deformable =
                        uvdDeformable(candidate, graph.detour(seen[i], graph.state(c), seen[j]), uvdResolution, ptc);
                    statistics.add(Statistic::uvdChecks, 1);
                    if (!deformable)
                        return Insertion::Dropped;
                    if (*deformable)
                    {
                        useful = false;
                        break;
                    }
                }
                if (useful)
                {
                    graph.addConnector(q, {seen[i], seen[j]});
                    return Insertion::Connector;
                }
            }
        return Insertion::Dropped;
    }

    std::optional<unsigned int> growUntilConnected(VisibilityGraph &graph, SeededSampler &sampler,
                                                   unsigned int firstBatch, unsigned int nextBatch,
                                                   unsigned int attempts,
                                                   const std::function<void(const ompl::base::State *)> &insert,
                                                   const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto &si = *graph.spaceInformation();
        ompl::base::State *q = si.allocState();
        unsigned int used = 0;
        bool connected = false;
        // Each draw is followed by an insertion far dearer than a question.
        PeriodicCheck stop(ptc, 1);
        for (unsigned int batch = firstBatch; !stop.fired(); batch = nextBatch)
        {
            auto budget = static_cast<unsigned long long>(batch) * attempts;
            for (unsigned int i = 0; i < batch && sampleValid(sampler, si, q, budget, stop); ++i, ++used)
                insert(q);
            if ((connected = graph.connectsQuery()))
                break;
        }
        si.freeState(q);
        return connected ? std::optional<unsigned int>(used) : std::nullopt;
    }
} // namespace ctopprm
