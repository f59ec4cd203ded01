#include "clustering/ConnectionPaths.h"

#include "pipeline/Deformation.h"
#include "pipeline/PathMoves.h"
#include "pipeline/PathShortening.h"

namespace ctopprm
{
    ConnectionPaths::ConnectionPaths(const Roadmap &roadmap, double uvdResolution, PlannerStatistics &statistics)
        : roadmap_(roadmap), uvdResolution_(uvdResolution), statistics_(statistics), pool_(roadmap.spaceInformation())
    {}

    std::shared_ptr<const ompl::geometric::PathGeometric>
    ConnectionPaths::path(const Clustering &clustering, const ClusterBridge &bridge,
                          const ompl::base::PlannerTerminationCondition &ptc)
    {
        return shortened(bridgePath(clustering, bridge), ptc);
    }

    std::shared_ptr<const ompl::geometric::PathGeometric>
    ConnectionPaths::shortened(const std::vector<Vertex> &vertices, const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto found = paths_.find(vertices);
        if (found != paths_.end())
            return found->second;
        return shortenAndKeep(vertices, RoadmapPathView(roadmap_, vertices).path(), ptc);
    }

    std::shared_ptr<const ompl::geometric::PathGeometric>
    ConnectionPaths::shortened(const std::vector<Vertex> &vertices, const ompl::geometric::PathGeometric &raw,
                               const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto found = paths_.find(vertices);
        if (found != paths_.end())
            return found->second;
        return shortenAndKeep(vertices, raw, ptc);
    }

    std::shared_ptr<const ompl::geometric::PathGeometric>
    ConnectionPaths::shortenAndKeep(const std::vector<Vertex> &vertices, const ompl::geometric::PathGeometric &raw,
                                    const ompl::base::PlannerTerminationCondition &ptc)
    {
        auto shortened = shortenPath(raw, uvdResolution_, ptc, pool_);
        // Its states handed over, not copied (PathGeometric has no move constructor).
        auto result = std::make_shared<ompl::geometric::PathGeometric>(shortened.getSpaceInformation());
        swapStates(*result, shortened);
        // An interrupted shortening is valid but unfinished: do not remember it.
        if (!ptc)
            paths_.emplace(vertices, result);
        return result;
    }

    std::optional<bool> ConnectionPaths::deformable(const Clustering &clustering, const Connection &connection,
                                                    const ompl::base::PlannerTerminationCondition &ptc)
    {
        return deformable(
            std::make_pair(bridgePath(clustering, connection.shortest), bridgePath(clustering, connection.longest)),
            ptc);
    }

    std::optional<bool> ConnectionPaths::deformable(const Clustering &clustering, const ClusterCycle &cycle,
                                                    const ompl::base::PlannerTerminationCondition &ptc)
    {
        return deformable(cyclePaths(clustering, cycle), ptc);
    }

    std::optional<bool> ConnectionPaths::deformable(std::pair<std::vector<Vertex>, std::vector<Vertex>> key,
                                                    const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (key.first == key.second)
            return true;
        const auto found = deformable_.find(key);
        if (found != deformable_.end())
            return found->second;
        // Two roadmap paths whose chords at equal fractions are all free are
        // deformable as they are: no shortening needed (a third of the
        // clustering's motion checks on the windows maps; docs/benchmarks.md,
        // "Connections deformable before shortening"). On the building four
        // in five of these tests find every chord free.
        const RoadmapPathView viewFirst(roadmap_, key.first);
        const RoadmapPathView viewSecond(roadmap_, key.second);
        const auto &rawFirst = viewFirst.path();
        const auto &rawSecond = viewSecond.path();
        const auto freeAsTheyAre = uvdEqualFractionsFree(rawFirst, rawSecond, uvdResolution_, ptc, pool_);
        statistics_.add(Statistic::uvdChecks, 1);
        if (freeAsTheyAre == true && !ptc)
        {
            deformable_.emplace(std::move(key), true);
            return true;
        }
        const auto first = shortened(key.first, rawFirst, ptc);
        const auto second = shortened(key.second, rawSecond, ptc);
        const auto answer = uvdDeformable(*first, *second, uvdResolution_, ptc, pool_);
        statistics_.add(Statistic::uvdChecks, 1);
        // A shortening cut short by ptc gives paths that are not the connection's: forget both.
        if (answer && !ptc)
            deformable_.emplace(std::move(key), *answer);
        return ptc ? std::nullopt : answer;
    }
} // namespace ctopprm
