#include "ConnectionPaths.h"

#include "Deformation.h"
#include "PathShortening.h"

namespace ctopprm
{
    ConnectionPaths::ConnectionPaths(const Roadmap &roadmap, double resolution)
        : roadmap_(roadmap), resolution_(resolution)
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
        ompl::geometric::PathGeometric raw(roadmap_.spaceInformation());
        for (Vertex v : vertices)
            raw.append(roadmap_.state(v));
        auto result = std::make_shared<const ompl::geometric::PathGeometric>(shortenPath(raw, resolution_, ptc));
        // An interrupted shortening is valid but unfinished: do not remember it.
        if (!ptc)
            paths_.emplace(vertices, result);
        return result;
    }

    bool ConnectionPaths::deformable(const Clustering &clustering, const Connection &connection,
                                     const ompl::base::PlannerTerminationCondition &ptc)
    {
        auto key =
            std::make_pair(bridgePath(clustering, connection.shortest), bridgePath(clustering, connection.longest));
        if (key.first == key.second)
            return true;
        const auto found = deformable_.find(key);
        if (found != deformable_.end())
            return found->second;
        const auto shortest = shortened(key.first, ptc);
        const auto longest = shortened(key.second, ptc);
        const bool answer = uvdDeformable(*shortest, *longest, resolution_, ptc);
        ++checks_;
        if (!ptc)
            deformable_.emplace(std::move(key), answer);
        return answer;
    }
} // namespace ctopprm
