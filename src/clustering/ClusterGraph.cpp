#include "clustering/ClusterGraph.h"

#include "clustering/ConnectionPaths.h"
#include "pipeline/StateDistance.h"

namespace ctopprm
{
    PathGraph buildClusterGraph(const Roadmap &roadmap, const Clustering &clustering,
                                const std::vector<Connection> &connections, ConnectionPaths &paths,
                                const ompl::base::PlannerTerminationCondition &ptc)
    {
        PathGraph result;
        result.graph = PathGraph::Graph(clustering.clusterCount());
        result.start = static_cast<std::size_t>(clustering.cluster[roadmap.start()]);
        result.goal = static_cast<std::size_t>(clustering.cluster[roadmap.goal()]);
        const auto &si = roadmap.spaceInformation();
        result.si = si;
        result.startState = roadmap.state(roadmap.start());
        result.goalState = roadmap.state(roadmap.goal());
        for (const auto &c : connections)
        {
            if (ptc)
                break;
            auto path = paths.path(clustering, c.shortest, ptc);
            const double length = pathLength(*path);
            auto portal = std::make_shared<ompl::base::ScopedState<>>(si);
            si->getStateSpace()->interpolate(roadmap.state(c.shortest.u), roadmap.state(c.shortest.v), 0.5,
                                             portal->get());
            boost::add_edge(static_cast<std::size_t>(c.a), static_cast<std::size_t>(c.b),
                            PathGraphEdge{std::move(path), length, std::move(portal)}, result.graph);
        }
        return result;
    }
} // namespace ctopprm
