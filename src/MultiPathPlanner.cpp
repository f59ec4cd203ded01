#include <ctopprm/MultiPathPlanner.h>

#include "pipeline/PathFiltering.h"
#include "pipeline/PathShortening.h"
#include "pipeline/SeededSampler.h"
#include "pipeline/StageTimer.h"
#include "pipeline/StatePool.h"

#include <ompl/base/GenericParam.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Exception.h>

namespace ctopprm
{
    namespace
    {
        /// An OMPL parameter read by ctopprm's strict parser: OMPL's own
        /// SpecificParam reads "5e2" as 5 and "-1" as 4294967295.
        class StrictParam : public ompl::base::GenericParam
        {
        public:
            StrictParam(const std::string &name, std::string planner, std::function<void(const std::string &)> set,
                        std::function<std::string()> get)
                : GenericParam(name), planner_(std::move(planner)), set_(std::move(set)), get_(std::move(get))
            {}

            bool setValue(const std::string &value) override
            {
                try
                {
                    set_(value);
                    return true;
                }
                catch (const std::invalid_argument &e)
                {
                    OMPL_ERROR("%s: %s", planner_.c_str(), e.what());
                    return false;
                }
            }

            std::string getValue() const override { return get_(); }

        private:
            std::string planner_;
            std::function<void(const std::string &)> set_;
            std::function<std::string()> get_;
        };
    } // namespace

    MultiPathPlanner::MultiPathPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name,
                                       bool clusters)
        : ompl::base::Planner(si, name)
    {
        specs_.recognizedGoal = ompl::base::GOAL_SAMPLEABLE_REGION;
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.multithreaded = false;
        specs_.directed = false;
        for (const auto &info : statisticTable)
            if (clusters || !info.clusteringOnly)
                addPlannerProgressProperty(info.property,
                                           [this, id = info.id] { return formatNumber(statistics_[id]); });
    }

    MultiPathPlanner::~MultiPathPlanner()
    {
        // Derived parts are gone by now; only the query states are left to free.
        for (auto **s : {&start_, &goal_})
            if (*s != nullptr)
                si_->freeState(*s);
    }

    void MultiPathPlanner::declareSetting(const std::string &name, const std::string &suggestion,
                                          std::function<void(const std::string &)> set,
                                          std::function<std::string()> get)
    {
        auto param = std::make_shared<StrictParam>(name, getName(), std::move(set), std::move(get));
        param->setRangeSuggestion(suggestion);
        params().add(param);
    }

    void MultiPathPlanner::setup()
    {
        Planner::setup();
        checkSettings("setup");
    }

    void MultiPathPlanner::checkSettings(const char *caller) const
    {
        try
        {
            validateSettings();
        }
        catch (const std::invalid_argument &e)
        {
            throw ompl::Exception(getName() + "::" + caller, e.what());
        }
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
        for (auto **s : {&start_, &goal_})
            if (*s != nullptr)
            {
                si_->freeState(*s);
                *s = nullptr;
            }
    }

    void MultiPathPlanner::prepareSearch(const SolveContext &) {}

    std::optional<ompl::geometric::PathGeometric> MultiPathPlanner::roadmapPath() const
    {
        return std::nullopt;
    }

    std::optional<ompl::base::PlannerStatus>
    MultiPathPlanner::readQuery(const ompl::base::PlannerTerminationCondition &ptc)
    {
        // The query is read from the ProblemDefinition at every solve, so a new
        // start or goal is used even without clearQuery().
        auto *goal = dynamic_cast<ompl::base::GoalSampleableRegion *>(pdef_->getGoal().get());
        if (goal == nullptr)
        {
            OMPL_ERROR("%s: the goal must be a GoalSampleableRegion (a GoalState, for instance)", getName().c_str());
            return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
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
            return ompl::base::PlannerStatus::INVALID_START;
        }
        bool haveGoal = false;
        const unsigned int tries = std::min(100u, goal->maxSampleCount());
        for (unsigned int i = 0; i < tries && !haveGoal && !ptc; ++i)
        {
            goal->sampleGoal(goal_);
            haveGoal = valid(goal_);
        }
        if (!haveGoal && ptc)
        {
            OMPL_INFORM("%s: the time ran out before a goal state was sampled", getName().c_str());
            return ompl::base::PlannerStatus::TIMEOUT;
        }
        if (!haveGoal)
        {
            OMPL_ERROR("%s: no valid goal state", getName().c_str());
            return ompl::base::PlannerStatus::INVALID_GOAL;
        }
        return std::nullopt;
    }

    std::unique_ptr<SeededSampler> MultiPathPlanner::makeSampler() const
    {
        const auto &shared = sharedSettings();
        auto sampler =
            std::make_unique<SeededSampler>(si_, shared.seed != 0 ? shared.seed : ompl::RNG().getLocalSeed());
        if (!sampler->repeatable())
            OMPL_WARN("%s: OMPL's own sampler draws the samples of this state space; runs will not repeat for a seed",
                      getName().c_str());
        const auto &objective = pdef_->getOptimizationObjective();
        const bool pathLength =
            !objective || dynamic_cast<const ompl::base::PathLengthOptimizationObjective *>(objective.get());
        if (pathLength && !sampler->setInformed(start_, goal_, shared.ellipseRatio * si_->distance(start_, goal_)))
            OMPL_DEBUG("%s: uniform sampling (the informed ellipsoid needs an R^n space)", getName().c_str());
        return sampler;
    }

    double MultiPathPlanner::resolveUvdResolution() const
    {
        const double requested = sharedSettings().uvdResolution;
        const double extent = si_->getMaximumExtent();
        const double resolution = requested > 0.0 ? requested : si_->getStateValidityCheckingResolution() * extent;
        // A path is sampled every resolution: beyond a million samples across
        // the space the UVD check and shortening no longer fit in memory.
        if (!(resolution > 0.0) || extent / resolution > maxSamplesAcrossSpace)
            throw ompl::Exception(getName() + "::solve", "uvd_resolution " + formatNumber(resolution) +
                                                             " is below the space's extent / " +
                                                             formatNumber(maxSamplesAcrossSpace) + " (" +
                                                             formatNumber(extent / maxSamplesAcrossSpace) + ")");
        return resolution;
    }

    ompl::base::PlannerStatus MultiPathPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        // A parameter set after setup() must be checked too.
        checkSettings("solve");
        if (const auto failure = readQuery(ptc))
            return *failure;
        releaseRun();
        statistics_.reset();
        const auto sampler = makeSampler();
        const SolveContext context{start_, goal_, *sampler, resolveUvdResolution(), ptc, statistics_};

        bool connected = false;
        {
            StageTimer timer(statistics_, roadmapStage);
            connected = buildRoadmap(context);
        }
        if (!connected)
        {
            OMPL_INFORM("%s: no path in a roadmap of %.0f vertices before the time ran out", getName().c_str(),
                        statistics_[Statistic::roadmapVertices]);
            return ompl::base::PlannerStatus::TIMEOUT;
        }
        {
            StageTimer timer(statistics_, clusteringStage);
            prepareSearch(context);
        }
        RawPaths raw;
        // A search after the time is up finds nothing, and a stopped
        // prepareSearch() may have left nothing to search.
        if (!ptc)
        {
            StageTimer timer(statistics_, pathSearchStage);
            raw = findRawPaths(context);
        }
        if (observer_)
            observer_(PathStage::raw, 0, raw.paths());
        auto fallback = roadmapPath();
        if (!fallback && !raw.empty())
            fallback = raw.paths().front();
        auto classes = firstClasses(raw, std::move(fallback), context.uvdResolution, ptc);
        statistics_.set(Statistic::rounds, 1);
        publish(classes, false);
        if (passLimit() > 1)
        {
            for (const auto &path : classes)
                reportNewClass(path);
            anytimeRounds(context, classes);
        }
        if (statistics_[Statistic::distinctPaths] == 0)
            return ompl::base::PlannerStatus::TIMEOUT;
        OMPL_INFORM("%s: %.0f distinct paths of %.0f candidates, roadmap of %.0f vertices", getName().c_str(),
                    statistics_[Statistic::distinctPaths], statistics_[Statistic::rawPaths],
                    statistics_[Statistic::roadmapVertices]);
        return ompl::base::PlannerStatus::EXACT_SOLUTION;
    }

    std::vector<ompl::geometric::PathGeometric>
    MultiPathPlanner::firstClasses(const RawPaths &raw, std::optional<ompl::geometric::PathGeometric> fallback,
                                   double uvdResolution, const ompl::base::PlannerTerminationCondition &ptc)
    {
        StageTimer timer(statistics_, filteringStage);
        statistics_.add(Statistic::rawPaths, static_cast<double>(raw.size()));
        auto paths = filterPaths(raw.paths(), filterSettings(uvdResolution), ptc, statistics_, observer_);
        if (paths.empty() && fallback)
        {
            OMPL_INFORM("%s: no distinct path finished; returning a roadmap path", getName().c_str());
            StatePool pool(si_);
            paths.push_back(ptc ? *fallback : shortenPath(*fallback, uvdResolution, ptc, pool));
        }
        return paths;
    }

    void MultiPathPlanner::anytimeRounds(const SolveContext &context,
                                         std::vector<ompl::geometric::PathGeometric> &classes)
    {
        const auto &ptc = context.ptc;
        while (!ptc && statistics_[Statistic::rounds] < passLimit())
        {
            {
                StageTimer timer(statistics_, roadmapStage);
                if (!growRoadmap(context))
                    return;
            }
            {
                StageTimer timer(statistics_, clusteringStage);
                prepareSearch(context);
            }
            if (ptc)
                return;
            RawPaths raw;
            {
                StageTimer timer(statistics_, pathSearchStage);
                raw = findRawPaths(context);
            }
            if (ptc)
                return;
            StageTimer timer(statistics_, filteringStage);
            statistics_.add(Statistic::rawPaths, static_cast<double>(raw.size()));
            const auto settings = filterSettings(context.uvdResolution);
            auto found = filterPaths(raw.paths(), settings, ptc, statistics_);
            classes = mergeClasses(classes, std::move(found), settings, ptc, statistics_,
                                   [this](const auto &path) { reportNewClass(path); });
            statistics_.add(Statistic::rounds, 1);
            publish(classes, true);
        }
    }

    FilterSettings MultiPathPlanner::filterSettings(double uvdResolution) const
    {
        FilterSettings filter;
        filter.kappaS = sharedSettings().kappaS;
        filter.uvdResolution = uvdResolution;
        return filter;
    }

    void MultiPathPlanner::reportNewClass(const ompl::geometric::PathGeometric &path) const
    {
        const auto &callback = pdef_->getIntermediateSolutionCallback();
        if (!callback)
            return;
        std::vector<const ompl::base::State *> states;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            states.push_back(path.getState(static_cast<unsigned int>(i)));
        const auto &objective = pdef_->getOptimizationObjective();
        callback(this, states, objective ? path.cost(objective) : ompl::base::Cost(path.length()));
    }

    void MultiPathPlanner::publish(const std::vector<ompl::geometric::PathGeometric> &classes, bool replace)
    {
        if (replace)
            pdef_->clearSolutionPaths();
        statistics_.set(Statistic::distinctPaths, static_cast<double>(classes.size()));
        for (const auto &p : classes)
            pdef_->addSolutionPath(std::make_shared<ompl::geometric::PathGeometric>(p), false, 0.0, getName());
    }

    unsigned int MultiPathPlanner::passLimit() const
    {
        return 1;
    }

    bool MultiPathPlanner::growRoadmap(const SolveContext &)
    {
        return false;
    }
} // namespace ctopprm
