#include <ctopprm/MultiPathPlanner.h>

#include "PathFiltering.h"
#include "PathShortening.h"
#include "SeededSampler.h"
#include "Stopwatch.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace ctopprm
{
    MultiPathPlanner::MultiPathPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name)
        : ompl::base::Planner(si, name)
    {
        specs_.recognizedGoal = ompl::base::GOAL_SAMPLEABLE_REGION;
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.multithreaded = false;
        specs_.directed = false;
    }

    MultiPathPlanner::~MultiPathPlanner()
    {
        // Derived parts are gone by now; only the query states are left to free.
        for (auto **s : {&start_, &goal_})
            if (*s != nullptr)
                si_->freeState(*s);
    }

    void MultiPathPlanner::addStatisticsProperties(bool clusterStages)
    {
        auto count = [this](const char *name, const std::atomic<std::size_t> &value) {
            addPlannerProgressProperty(std::string(name) + " INTEGER",
                                       [&value] { return std::to_string(value.load()); });
        };
        auto real = [this](const char *name, const std::atomic<double> &value) {
            addPlannerProgressProperty(std::string(name) + " REAL", [&value] { return ompl::toString(value.load()); });
        };
        count("roadmap vertices", roadmapVertices_);
        count("roadmap edges", roadmapEdges_);
        count("uvd checks", uvdChecks_);
        count("raw paths", rawPaths_);
        count("distinct paths", distinctPaths_);
        real("roadmap time ms", roadmapMs_);
        real("path search time ms", pathSearchMs_);
        real("filtering time ms", filteringMs_);
        if (!clusterStages)
            return;
        count("clusters", clusters_);
        real("clustering time ms", clusteringMs_);
    }

    void MultiPathPlanner::clear()
    {
        Planner::clear();
        release();
    }

    void MultiPathPlanner::clearQuery()
    {
        // OMPL's Planner::clearQuery() would call clear(); pis_ is all it needs reset.
        pis_.restart();
        release();
    }

    void MultiPathPlanner::release()
    {
        releaseRun();
        paths_.clear();
        for (auto **s : {&start_, &goal_})
            if (*s != nullptr)
            {
                si_->freeState(*s);
                *s = nullptr;
            }
    }

    bool MultiPathPlanner::beginSolve(const ompl::base::PlannerTerminationCondition &ptc,
                                      ompl::base::PlannerStatus &failure)
    {
        checkValidity();
        // The query is read from the ProblemDefinition at every solve, so a new
        // start or goal is used even without clearQuery().
        auto *goal = dynamic_cast<ompl::base::GoalSampleableRegion *>(pdef_->getGoal().get());
        if (goal == nullptr)
        {
            OMPL_ERROR("%s: the goal must be a GoalSampleableRegion (a GoalState, for instance)", getName().c_str());
            failure = ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            return false;
        }
        if (start_ == nullptr)
            start_ = si_->allocState();
        if (goal_ == nullptr)
            goal_ = si_->allocState();
        auto valid = [this](const ompl::base::State *s) { return si_->satisfiesBounds(s) && si_->isValid(s); };
        bool haveStart = false;
        for (unsigned int i = 0; i < pdef_->getStartStateCount() && !haveStart; ++i)
        {
            si_->copyState(start_, pdef_->getStartState(i));
            haveStart = valid(start_);
        }
        if (!haveStart)
        {
            OMPL_ERROR("%s: no valid start state", getName().c_str());
            failure = ompl::base::PlannerStatus::INVALID_START;
            return false;
        }
        bool haveGoal = false;
        const unsigned int tries = std::min(100u, goal->maxSampleCount());
        for (unsigned int i = 0; i < tries && !haveGoal && !ptc; ++i)
        {
            goal->sampleGoal(goal_);
            haveGoal = valid(goal_);
        }
        if (!haveGoal)
        {
            OMPL_ERROR("%s: no valid goal state", getName().c_str());
            failure = ompl::base::PlannerStatus::INVALID_GOAL;
            return false;
        }
        releaseRun();
        paths_.clear();
        publish({});
        return true;
    }

    std::unique_ptr<SeededSampler> MultiPathPlanner::makeSampler(unsigned int seed, double ellipseRatio) const
    {
        auto sampler = std::make_unique<SeededSampler>(si_, seed != 0 ? seed : ompl::RNG().getLocalSeed());
        if (!sampler->repeatable())
            OMPL_WARN("%s: OMPL's own sampler draws the samples of this state space; runs will not repeat for a seed",
                      getName().c_str());
        const auto &objective = pdef_->getOptimizationObjective();
        const bool pathLength =
            !objective || dynamic_cast<const ompl::base::PathLengthOptimizationObjective *>(objective.get());
        if (pathLength && !sampler->setInformed(start_, goal_, ellipseRatio * si_->distance(start_, goal_)))
            OMPL_DEBUG("%s: uniform sampling (the informed ellipsoid needs an R^n space)", getName().c_str());
        return sampler;
    }

    double MultiPathPlanner::resolveResolution(double uvdResolution) const
    {
        return uvdResolution > 0.0 ? uvdResolution
                                   : si_->getStateValidityCheckingResolution() * si_->getMaximumExtent();
    }

    ompl::base::PlannerStatus MultiPathPlanner::finish(std::vector<ompl::geometric::PathGeometric> raw, double kappaS,
                                                       double resolution,
                                                       const std::optional<ompl::geometric::PathGeometric> &fallback,
                                                       const ompl::base::PlannerTerminationCondition &ptc,
                                                       PlannerStatistics &stats)
    {
        const auto began = ompl::time::now();
        stats.rawPaths = raw.size();
        paths_ = filterPaths(std::move(raw), {kappaS, resolution}, ptc);
        if (paths_.empty() && fallback)
        {
            OMPL_INFORM("%s: no distinct path finished; returning the roadmap's shortest path", getName().c_str());
            paths_.push_back(ptc ? *fallback : shortenPath(*fallback, resolution, ptc));
        }
        stats.distinctPaths = paths_.size();
        stats.filteringMs = millisecondsSince(began);
        publish(stats);
        if (paths_.empty())
            return ompl::base::PlannerStatus::TIMEOUT;
        for (const auto &p : paths_)
            pdef_->addSolutionPath(std::make_shared<ompl::geometric::PathGeometric>(p), false, 0.0, getName());
        OMPL_INFORM("%s: %zu distinct paths of %zu candidates, roadmap of %zu vertices", getName().c_str(),
                    stats.distinctPaths, stats.rawPaths, stats.roadmapVertices);
        return ompl::base::PlannerStatus::EXACT_SOLUTION;
    }

    void MultiPathPlanner::publish(const PlannerStatistics &s)
    {
        roadmapVertices_ = s.roadmapVertices;
        roadmapEdges_ = s.roadmapEdges;
        clusters_ = s.clusters;
        uvdChecks_ = s.uvdChecks;
        rawPaths_ = s.rawPaths;
        distinctPaths_ = s.distinctPaths;
        roadmapMs_ = s.roadmapMs;
        clusteringMs_ = s.clusteringMs;
        pathSearchMs_ = s.pathSearchMs;
        filteringMs_ = s.filteringMs;
    }

    PlannerStatistics MultiPathPlanner::statistics() const
    {
        PlannerStatistics s;
        s.roadmapVertices = roadmapVertices_;
        s.roadmapEdges = roadmapEdges_;
        s.clusters = clusters_;
        s.uvdChecks = uvdChecks_;
        s.rawPaths = rawPaths_;
        s.distinctPaths = distinctPaths_;
        s.roadmapMs = roadmapMs_;
        s.clusteringMs = clusteringMs_;
        s.pathSearchMs = pathSearchMs_;
        s.filteringMs = filteringMs_;
        return s;
    }
} // namespace ctopprm
