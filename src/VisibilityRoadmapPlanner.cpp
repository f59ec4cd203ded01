#include <ctopprm/VisibilityRoadmapPlanner.h>

#include "PathSearch.h"
#include "SeededSampler.h"
#include "Stopwatch.h"
#include "VisibilityGraph.h"

#include <limits>

namespace ctopprm
{
    VisibilityRoadmapPlanner::VisibilityRoadmapPlanner(const ompl::base::SpaceInformationPtr &si,
                                                       const std::string &name)
        : MultiPathPlanner(si, name)
    {
        declareSettings(settings_);
        addStatisticsProperties(false);
    }

    VisibilityRoadmapPlanner::~VisibilityRoadmapPlanner() = default;

    void VisibilityRoadmapPlanner::releaseRun()
    {
        graph_.reset();
    }

    void VisibilityRoadmapPlanner::setSettings(const VisibilityPRMSettings &settings)
    {
        checkRanges(settings);
        settings_ = settings;
    }

    ompl::base::PlannerStatus VisibilityRoadmapPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        ompl::base::PlannerStatus failure;
        if (!beginSolve(ptc, failure))
            return failure;
        graph_ = std::make_unique<VisibilityGraph>(si_, start(), goal());
        const double resolution = resolveResolution(settings_.uvdResolution);
        PlannerStatistics stats;

        auto began = ompl::time::now();
        const auto sampler = makeSampler(settings_.seed, settings_.ellipseRatio);
        const bool connected = buildRoadmap(*graph_, *sampler, resolution, ptc);
        stats.roadmapVertices = boost::num_vertices(graph_->graph());
        stats.roadmapEdges = boost::num_edges(graph_->graph());
        stats.roadmapMs = millisecondsSince(began);
        publish(stats);
        if (!connected)
            return ompl::base::PlannerStatus::TIMEOUT;

        began = ompl::time::now();
        const auto search = graph_->toClusterGraph();
        std::vector<ompl::geometric::PathGeometric> raw;
        for (const auto &p :
             findClusterPaths(search, 0, 1, std::numeric_limits<double>::infinity(), settings_.maxRawPaths, ptc))
            raw.push_back(assemblePath(si_, search, p));
        stats.pathSearchMs = millisecondsSince(began);
        std::optional<ompl::geometric::PathGeometric> fallback;
        if (!raw.empty())
            fallback = raw.front();
        return finish(std::move(raw), settings_.kappaS, resolution, fallback, ptc, stats);
    }

    void VisibilityRoadmapPlanner::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        if (graph_)
            graph_->addTo(data);
    }
} // namespace ctopprm
