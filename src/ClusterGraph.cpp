#include "ClusterGraph.h"

#include "ConnectionPaths.h"

namespace ctopprm
{
    ClusterGraph buildClusterGraph(const Clustering &clustering, const std::vector<Connection> &connections,
                                   ConnectionPaths &paths, const ompl::base::PlannerTerminationCondition &ptc)
    {
        ClusterGraph graph(clustering.clusterCount());
        for (const auto &c : connections)
        {
            if (ptc)
                break;
            auto path = paths.path(clustering, c.shortest, ptc);
            const double length = path->length();
            boost::add_edge(static_cast<std::size_t>(c.a), static_cast<std::size_t>(c.b),
                            ClusterGraphEdge{std::move(path), length}, graph);
        }
        return graph;
    }
} // namespace ctopprm
