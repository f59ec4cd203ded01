#include <ctopprm/BlockingSpheresPRM.h>

#include "BlockingSpheres.h"
#include "PlannerDataExport.h"
#include "Roadmap.h"
#include "SeededSampler.h"
#include "Stopwatch.h"

#include <ompl/base/PlannerData.h>

namespace ctopprm
{
    struct BlockingSpheresPRM::Run
    {
        explicit Run(const ompl::base::SpaceInformationPtr &si) : roadmap(si) {}
        Roadmap roadmap;
        std::vector<bool> blocked;
    };

    BlockingSpheresPRM::BlockingSpheresPRM(const ompl::base::SpaceInformationPtr &si)
        : MultiPathPlanner(si, "B. spheres")
    {
        declareSettings(settings_);
        addStatisticsProperties(false);
    }

    BlockingSpheresPRM::~BlockingSpheresPRM() = default;

    void BlockingSpheresPRM::releaseRun()
    {
        run_.reset();
    }

    void BlockingSpheresPRM::setSettings(const BlockingSpheresSettings &settings)
    {
        checkRanges(settings);
        settings_ = settings;
    }

    ompl::base::PlannerStatus BlockingSpheresPRM::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        ompl::base::PlannerStatus failure;
        if (!beginSolve(ptc, failure))
            return failure;
        run_ = std::make_unique<Run>(si_);
        auto &roadmap = run_->roadmap;
        const double resolution = resolveResolution(settings_.uvdResolution);
        PlannerStatistics stats;
        const auto sampler = makeSampler(settings_.seed, settings_.ellipseRatio);
        const auto shortest =
            buildConnectedRoadmap(roadmap, start(), goal(), *sampler,
                                  {settings_.samples, settings_.neighbours, settings_.samplingAttempts}, ptc, stats);
        publish(stats);
        if (!shortest)
            return ompl::base::PlannerStatus::TIMEOUT;

        const auto began = ompl::time::now();
        run_->blocked.assign(roadmap.vertexCount(), false);
        const auto checker = si_->getStateValidityChecker();
        const auto found = findBlockedPaths(
            roadmap, [&checker](const ompl::base::State *s) { return checker->clearance(s); }, settings_.maxPaths,
            run_->blocked, ptc);
        std::vector<ompl::geometric::PathGeometric> raw;
        for (const auto &f : found)
            raw.push_back(toPath(roadmap, f.path));
        if (settings_.splice != 0)
            for (const auto &p : splicePaths(roadmap, found, run_->blocked, ptc))
                raw.push_back(toPath(roadmap, p));
        stats.pathSearchMs = millisecondsSince(began);
        return finish(std::move(raw), settings_.kappaS, resolution, toPath(roadmap, *shortest), ptc, stats);
    }

    void BlockingSpheresPRM::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        if (!run_)
            return;
        const auto &roadmap = run_->roadmap;
        const auto &g = roadmap.graph();
        addToPlannerData(
            g, data, [&](Vertex v) { return roadmap.state(v); },
            [&](Vertex v) { return v < run_->blocked.size() && run_->blocked[v] ? 1 : 0; },
            [&](RoadmapGraph::edge_descriptor e) { return g[e].length; });
    }
} // namespace ctopprm
