#include <ctopprm/CTopPRM.h>

#include <ctopprm/PlannerDataProperties.h>

#include "CentroidSelection.h"
#include "ClusterGraph.h"
#include "ConnectionPaths.h"
#include "PathSearch.h"
#include "PlannerDataExport.h"
#include "Roadmap.h"
#include "SeededSampler.h"
#include "Stopwatch.h"

#include <ompl/base/PlannerData.h>
#include <ompl/util/Exception.h>

namespace ctopprm
{
    /// What one solve built, kept for getPlannerData().
    struct CTopPRM::Run
    {
        explicit Run(const ompl::base::SpaceInformationPtr &si) : roadmap(si) {}

        Roadmap roadmap;
        Clustering clustering;
        ClusterGraph clusterGraph;
    };

    CTopPRM::CTopPRM(const ompl::base::SpaceInformationPtr &si) : MultiPathPlanner(si, "CTopPRM")
    {
        declareSettings(settings_);
        addStatisticsProperties(true);
    }

    CTopPRM::~CTopPRM() = default;

    void CTopPRM::releaseRun()
    {
        run_.reset();
    }

    void CTopPRM::setSettings(const CTopPRMSettings &settings)
    {
        settings.validate();
        settings_ = settings;
        setup_ = false;
    }

    void CTopPRM::setup()
    {
        Planner::setup();
        try
        {
            settings_.validate();
        }
        catch (const std::invalid_argument &e)
        {
            throw ompl::Exception(getName() + "::setup", e.what());
        }
        resolution_ = resolveResolution(settings_.uvdResolution);
    }

    ompl::base::PlannerStatus CTopPRM::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        ompl::base::PlannerStatus failure;
        if (!beginSolve(ptc, failure))
            return failure;
        // Again here: a parameter set after setup() must count too.
        resolution_ = resolveResolution(settings_.uvdResolution);
        run_ = std::make_unique<Run>(si_);
        PlannerStatistics stats;

        // Roadmap.
        Roadmap &roadmap = run_->roadmap;
        const auto sampler = makeSampler(settings_.seed, settings_.ellipseRatio);
        const auto shortest =
            buildConnectedRoadmap(roadmap, start(), goal(), *sampler,
                                  {settings_.samples, settings_.neighbours, settings_.samplingAttempts}, ptc, stats);
        publish(stats);
        if (!shortest)
        {
            OMPL_INFORM("%s: no path in a roadmap of %zu vertices before the time ran out", getName().c_str(),
                        roadmap.vertexCount());
            return ompl::base::PlannerStatus::TIMEOUT;
        }

        // Clusters and the cluster graph.
        auto began = ompl::time::now();
        ConnectionPaths connectionPaths(roadmap, resolution_);
        run_->clustering =
            refineClusters(roadmap, connectionPaths, {settings_.minClusters, settings_.maxClusters}, ptc);
        run_->clusterGraph = buildClusterGraph(run_->clustering, findConnections(roadmap.graph(), run_->clustering),
                                               connectionPaths, ptc);
        stats.clusters = run_->clustering.clusterCount();
        stats.uvdChecks = connectionPaths.checks();
        stats.clusteringMs = millisecondsSince(began);
        publish(stats);

        // Candidate paths.
        began = ompl::time::now();
        std::vector<ompl::geometric::PathGeometric> raw;
        for (const auto &clusterPath :
             findClusterPaths(run_->clusterGraph, Roadmap::start, Roadmap::goal, settings_.kappaP * shortest->length,
                              settings_.maxRawPaths, ptc))
            raw.push_back(assemblePath(si_, run_->clusterGraph, clusterPath));
        stats.pathSearchMs = millisecondsSince(began);

        return finish(std::move(raw), settings_.kappaS, resolution_, toPath(roadmap, *shortest), ptc, stats);
    }

    void CTopPRM::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        if (!run_)
            return;
        const auto &roadmap = run_->roadmap;
        const auto &clustering = run_->clustering;
        const auto &g = roadmap.graph();
        addToPlannerData(
            g, data, [&](Vertex v) { return roadmap.state(v); },
            [&](Vertex v) { return v < clustering.cluster.size() ? clustering.cluster[v] : -1; },
            [&](RoadmapGraph::edge_descriptor e) { return g[e].length; });
        std::vector<unsigned int> centroids(clustering.centroids.begin(), clustering.centroids.end());
        data.properties[property::centroidVertices] = formatIndexList(centroids);
        std::vector<unsigned int> clusterEdges;
        const auto &cg = run_->clusterGraph;
        for (const auto e : boost::make_iterator_range(boost::edges(cg)))
        {
            clusterEdges.push_back(static_cast<unsigned int>(boost::source(e, cg)));
            clusterEdges.push_back(static_cast<unsigned int>(boost::target(e, cg)));
        }
        data.properties[property::clusterGraphEdges] = formatIndexList(clusterEdges);
    }
} // namespace ctopprm
