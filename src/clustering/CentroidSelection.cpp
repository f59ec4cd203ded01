#include "clustering/CentroidSelection.h"

#include "clustering/ConnectionPaths.h"
#include "pipeline/StateDistance.h"

#include <algorithm>
#include <limits>

namespace ctopprm
{
    namespace
    {
        double ratio(const Connection &c)
        {
            return c.shortest.cost > 0.0 ? c.longest.cost / c.shortest.cost : std::numeric_limits<double>::infinity();
        }

        /// The end of \p c's longest bridge nearer to its own centroid, unless it is a centroid already.
        std::optional<Vertex> splitPoint(const Connection &c, const Clustering &clustering)
        {
            Vertex first = c.longest.u;
            Vertex second = c.longest.v;
            if (clustering.distance[second] < clustering.distance[first])
                std::swap(first, second);
            for (Vertex v : {first, second})
                if (!clustering.isCentroid(v))
                    return v;
            return std::nullopt;
        }
    } // namespace

    std::optional<Vertex> chooseCentroid(const std::vector<Connection> &connections, const Clustering &clustering,
                                         const std::function<bool(const Connection &)> &deformable)
    {
        std::vector<const Connection *> order;
        for (const auto &c : connections)
            order.push_back(&c);
        std::stable_sort(order.begin(), order.end(),
                         [](const Connection *x, const Connection *y) { return ratio(*x) > ratio(*y); });
        for (const Connection *c : order)
        {
            const auto candidate = splitPoint(*c, clustering);
            if (candidate && !deformable(*c))
                return candidate;
        }
        return std::nullopt;
    }

    std::optional<Vertex> chooseLongestConnectionCentroid(const std::vector<Connection> &connections,
                                                          const Clustering &clustering)
    {
        std::vector<const Connection *> order;
        for (const auto &c : connections)
            order.push_back(&c);
        std::stable_sort(order.begin(), order.end(),
                         [](const Connection *x, const Connection *y) { return x->longest.cost > y->longest.cost; });
        for (const Connection *c : order)
            if (const auto candidate = splitPoint(*c, clustering))
                return candidate;
        return std::nullopt;
    }

    RefinementSettings refinementSettings(const CTopPRMSettings &settings)
    {
        RefinementSettings refinement;
        refinement.minClusters = settings.minClusters;
        refinement.maxClusters = settings.maxClusters;
        return refinement;
    }

    std::optional<Vertex> chooseCycleCentroid(const std::vector<ClusterCycle> &cycles, const Clustering &clustering,
                                              const std::function<bool(const ClusterCycle &)> &deformable)
    {
        std::vector<const ClusterCycle *> order;
        for (const auto &c : cycles)
            order.push_back(&c);
        std::stable_sort(order.begin(), order.end(),
                         [](const ClusterCycle *x, const ClusterCycle *y) { return x->width > y->width; });
        for (const ClusterCycle *c : order)
        {
            const Vertex far = clustering.distance[c->u] > clustering.distance[c->v] ? c->u : c->v;
            if (!clustering.isCentroid(far) && !deformable(*c))
                return far;
        }
        return std::nullopt;
    }

    Clustering refineClusters(const Roadmap &roadmap, ConnectionPaths &paths, const RefinementSettings &settings,
                              const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto &graph = roadmap.graph();
        Clustering clustering = clusterRoadmap(graph, {roadmap.start(), roadmap.goal()}, ptc);
        // An unfinished answer splits nothing; the loop then ends on ptc.
        const auto connectionDeformable = [&](const Connection &c) {
            return paths.deformable(clustering, c, ptc).value_or(true);
        };
        const auto cycleDeformable = [&](const ClusterCycle &c) {
            return paths.deformable(clustering, c, ptc).value_or(true);
        };
        const StateDistance distance(*roadmap.spaceInformation());
        const VertexDistance vertexDistance = [&](Vertex x, Vertex y) {
            return distance(roadmap.state(x), roadmap.state(y));
        };
        const BridgeDistance bridgeDistance = [&](const ClusterBridge &x, const ClusterBridge &y) {
            return distance(roadmap.state(x.u), roadmap.state(y.u)) + distance(roadmap.state(x.v), roadmap.state(y.v));
        };
        while (clustering.clusterCount() < settings.maxClusters && !ptc)
        {
            const auto connections = findConnections(graph, clustering, ptc, bridgeDistance);
            auto centroid = chooseCentroid(connections, clustering, connectionDeformable);
            if (!centroid && !ptc)
                centroid = chooseCycleCentroid(widestCycles(graph, clustering, vertexDistance, cyclesPerCluster, ptc),
                                               clustering, cycleDeformable);
            if (!centroid && !ptc && clustering.clusterCount() < settings.minClusters)
                centroid = chooseLongestConnectionCentroid(connections, clustering);
            if (!centroid || ptc)
                break;
            addCentroid(graph, clustering, *centroid, ptc);
        }
        return clustering;
    }
} // namespace ctopprm
