#include <ctopprm/comparison/BlockingSpheresPRM.h>

#include <ctopprm/PlannerDataProperties.h>

#include "comparison/BlockingSpheres.h"
#include "pipeline/PathMoves.h"
#include "pipeline/PlannerDataExport.h"
#include "pipeline/Roadmap.h"

#include <ompl/base/PlannerData.h>

namespace ctopprm
{
    struct BlockingSpheresPRM::Run : QueryRoadmap
    {
        using QueryRoadmap::QueryRoadmap;

        std::vector<bool> blocked;
    };

    BlockingSpheresPRM::BlockingSpheresPRM(const ompl::base::SpaceInformationPtr &si)
        : PlannerWithSettings(si, "BlockingSpheres", false)
    {}

    BlockingSpheresPRM::~BlockingSpheresPRM() = default;

    void BlockingSpheresPRM::releaseRun()
    {
        run_.reset();
    }

    bool BlockingSpheresPRM::buildRoadmap(const SolveContext &context)
    {
        run_ = std::make_unique<Run>(si_, context.start, context.goal);
        return run_->build(context.sampler, roadmapSettings(settings_), context.ptc, context.statistics);
    }

    RawPaths BlockingSpheresPRM::findRawPaths(const SolveContext &context)
    {
        const auto &roadmap = run_->roadmap;
        run_->blocked.assign(roadmap.vertexCount(), false);
        const auto checker = si_->getStateValidityChecker();
        const auto found = findBlockedPaths(
            roadmap, [&checker](const ompl::base::State *s) { return checker->clearance(s); }, settings_.maxPaths,
            run_->blocked, context.ptc);
        const auto spliced = settings_.splice != 0 ? splicePaths(roadmap, found, run_->blocked, context.ptc)
                                                   : std::vector<RoadmapPath>{};
        std::vector<ompl::geometric::PathGeometric> raw;
        raw.reserve(found.size() + spliced.size());
        auto add = [&](const RoadmapPath &p) {
            auto path = toPath(roadmap, p);
            appendMoved(raw, path);
        };
        for (const auto &f : found)
            add(f.path);
        for (const auto &p : spliced)
            add(p);
        return RawPaths(std::move(raw));
    }

    std::optional<ompl::geometric::PathGeometric> BlockingSpheresPRM::roadmapPath() const
    {
        return run_->shortestPath();
    }

    void BlockingSpheresPRM::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        if (!run_)
            return;
        const auto &roadmap = run_->roadmap;
        const auto &g = roadmap.graph();
        data.properties[property::vertexTag] = property::vertexTagBlocked;
        addToPlannerData(
            g, roadmap.start(), roadmap.goal(), data, [&](Vertex v) { return roadmap.state(v); },
            [&](Vertex v) { return v < run_->blocked.size() && run_->blocked[v] ? 1 : 0; },
            [&](RoadmapGraph::edge_descriptor e) { return g[e].length; });
    }
} // namespace ctopprm
