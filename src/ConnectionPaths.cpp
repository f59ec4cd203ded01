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
        auto vertices = bridgePath(clustering, bridge);
        const auto found = paths_.find(vertices);
        if (found != paths_.end())
            return found->second;
        ompl::geometric::PathGeometric raw(roadmap_.spaceInformation());
        for (Vertex v : vertices)
            raw.append(roadmap_.state(v));
        auto shortened = std::make_shared<const ompl::geometric::PathGeometric>(shortenPath(raw, resolution_, ptc));
        // An interrupted shortening is valid but unfinished: do not remember it.
        if (!ptc)
            paths_.emplace(std::move(vertices), shortened);
        return shortened;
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
        const auto shortest = path(clustering, connection.shortest, ptc);
        const auto longest = path(clustering, connection.longest, ptc);
        const bool answer = uvdDeformable(*shortest, *longest, resolution_, ptc);
        ++checks_;
        if (!ptc)
            deformable_.emplace(std::move(key), answer);
        return answer;
    }
} // namespace ctopprm
