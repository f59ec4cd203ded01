#include <ctopprm/CTopPRM.h>

#include <ctopprm/PlannerDataProperties.h>

#include "clustering/CentroidSelection.h"
#include "clustering/ClusterGraph.h"
#include "clustering/ConnectionPaths.h"
#include "pipeline/PathGraph.h"
#include "pipeline/PlannerDataExport.h"
#include "pipeline/Roadmap.h"

#include <ompl/base/PlannerData.h>

#include <limits>

namespace ctopprm
{
    /// What one solve built, kept for getPlannerData().
    struct CTopPRM::Run : QueryRoadmap
    {
        using QueryRoadmap::QueryRoadmap;

        Clustering clustering;
        PathGraph clusterGraph;
    };

    CTopPRM::CTopPRM(const ompl::base::SpaceInformationPtr &si) : PlannerWithSettings(si, "CTopPRM", true) {}

    CTopPRM::~CTopPRM() = default;

    void CTopPRM::releaseRun()
    {
        run_.reset();
    }

    bool CTopPRM::buildRoadmap(const SolveContext &context)
    {
        run_ = std::make_unique<Run>(si_, context.start, context.goal);
        auto roadmap = roadmapSettings(settings_);
        roadmap.bridges = {settings_.bridgeShare, settings_.bridgeAttempts, settings_.bridgeScale};
        return run_->build(context.sampler, roadmap, context.ptc, context.statistics);
    }

    unsigned int CTopPRM::passLimit() const
    {
        if (settings_.anytime == 0)
            return 1;
        return settings_.maxRounds == 0 ? std::numeric_limits<unsigned int>::max() : settings_.maxRounds;
    }

    bool CTopPRM::growRoadmap(const SolveContext &context)
    {
        return run_->grow(settings_.samples, context.ptc, context.statistics) && run_->shortest.has_value();
    }

    void CTopPRM::prepareSearch(const SolveContext &context)
    {
        ConnectionPaths connectionPaths(run_->roadmap, context.uvdResolution, context.statistics);
        run_->clustering = refineClusters(run_->roadmap, connectionPaths, refinementSettings(settings_), context.ptc);
        context.statistics.set(Statistic::clusters, static_cast<double>(run_->clustering.clusterCount()));
        // Finding the connections of a large roadmap takes ms, and the
        // search does not run after the time is up.
        if (context.ptc)
        {
            run_->clusterGraph = {};
            return;
        }
        run_->clusterGraph = buildClusterGraph(run_->roadmap, run_->clustering,
                                               findConnections(run_->roadmap.graph(), run_->clustering, context.ptc),
                                               connectionPaths, context.ptc);
    }

    RawPaths CTopPRM::findRawPaths(const SolveContext &context)
    {
        // The cluster graph has portals: a branch is measured through the
        // bridges between its clusters, not through their centroids.
        const auto revisits = settings_.clusterRevisits != 0 ? Revisits::one : Revisits::none;
        return assemblePaths(si_, run_->clusterGraph,
                             findGraphPaths(run_->clusterGraph, settings_.kappaP * run_->shortest->length,
                                            settings_.maxRawPaths, revisits, context.ptc));
    }

    std::optional<ompl::geometric::PathGeometric> CTopPRM::roadmapPath() const
    {
        return run_->shortestPath();
    }

    void CTopPRM::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        if (!run_)
            return;
        const auto &roadmap = run_->roadmap;
        const auto &clustering = run_->clustering;
        const auto &g = roadmap.graph();
        data.properties[property::vertexTag] = property::vertexTagCluster;
        addToPlannerData(
            g, roadmap.start(), roadmap.goal(), data, [&](Vertex v) { return roadmap.state(v); },
            [&](Vertex v) { return v < clustering.cluster.size() ? clustering.cluster[v] : -1; },
            [&](RoadmapGraph::edge_descriptor e) { return g[e].length; });
        std::vector<unsigned int> centroids(clustering.centroids.begin(), clustering.centroids.end());
        data.properties[property::centroidVertices] = formatIndexList(centroids);
        std::vector<unsigned int> clusterEdges;
        const auto &cg = run_->clusterGraph.graph;
        for (const auto e : boost::make_iterator_range(boost::edges(cg)))
        {
            clusterEdges.push_back(static_cast<unsigned int>(boost::source(e, cg)));
            clusterEdges.push_back(static_cast<unsigned int>(boost::target(e, cg)));
        }
        data.properties[property::clusterGraphEdges] = formatIndexList(clusterEdges);
    }
} // namespace ctopprm
