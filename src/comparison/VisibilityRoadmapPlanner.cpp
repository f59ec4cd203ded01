#include <ctopprm/comparison/VisibilityRoadmapPlanner.h>

#include "comparison/VisibilityGraph.h"
#include "pipeline/PathGraph.h"

#include <limits>

namespace ctopprm
{
    VisibilityRoadmapPlanner::VisibilityRoadmapPlanner(const ompl::base::SpaceInformationPtr &si,
                                                       const std::string &name)
        : PlannerWithSettings(si, name, false)
    {}

    VisibilityRoadmapPlanner::~VisibilityRoadmapPlanner() = default;

    void VisibilityRoadmapPlanner::releaseRun()
    {
        graph_.reset();
    }

    bool VisibilityRoadmapPlanner::buildRoadmap(const SolveContext &context)
    {
        graph_ = std::make_unique<VisibilityGraph>(si_, context.start, context.goal);
        const bool connected = growGraph(*graph_, context);
        context.statistics.set(Statistic::roadmapVertices, static_cast<double>(boost::num_vertices(graph_->graph())));
        context.statistics.set(Statistic::roadmapEdges, static_cast<double>(boost::num_edges(graph_->graph())));
        return connected;
    }

    RawPaths VisibilityRoadmapPlanner::findRawPaths(const SolveContext &context)
    {
        const auto search = graph_->toPathGraph();
        return assemblePaths(si_, search,
                             findGraphPaths(search, std::numeric_limits<double>::infinity(), settings_.maxRawPaths,
                                            Revisits::none, context.ptc));
    }

    void VisibilityRoadmapPlanner::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        if (graph_)
            graph_->addTo(data);
    }
} // namespace ctopprm
