#include <ctopprm/CTopPRM.h>

#include <ctopprm/PlannerDataProperties.h>

#include "CentroidSelection.h"
#include "ClusterGraph.h"
#include "ConnectionPaths.h"
#include "PathFiltering.h"
#include "PathSearch.h"
#include "PathShortening.h"
#include "Roadmap.h"
#include "SeededSampler.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <type_traits>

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

    namespace
    {
        double millisecondsSince(ompl::time::point start)
        {
            return 1000.0 * ompl::time::seconds(ompl::time::now() - start);
        }

        ompl::geometric::PathGeometric toPath(const Roadmap &roadmap, const RoadmapPath &path)
        {
            ompl::geometric::PathGeometric result(roadmap.spaceInformation());
            for (Vertex v : path.vertices)
                result.append(roadmap.state(v));
            return result;
        }
    } // namespace

    CTopPRM::CTopPRM(const ompl::base::SpaceInformationPtr &si) : ompl::base::Planner(si, "CTopPRM")
    {
        specs_.recognizedGoal = ompl::base::GOAL_SAMPLEABLE_REGION;
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.multithreaded = false;
        specs_.directed = false;

        forEachSetting([this](const auto &field) {
            using T = std::remove_reference_t<decltype(settings_.*field.member)>;
            params().declareParam<T>(
                field.name,
                [this, field](T value) {
                    checkSettingRange(field.name, static_cast<double>(value), field.min, field.max);
                    settings_.*field.member = value;
                },
                [this, field]() { return settings_.*field.member; });
            params()[field.name].setRangeSuggestion(field.rangeSuggestion);
        });

        auto count = [this](const char *name, const std::atomic<std::size_t> &value) {
            addPlannerProgressProperty(std::string(name) + " INTEGER",
                                       [&value] { return std::to_string(value.load()); });
        };
        auto real = [this](const char *name, const std::atomic<double> &value) {
            addPlannerProgressProperty(std::string(name) + " REAL", [&value] { return ompl::toString(value.load()); });
        };
        count("roadmap vertices", roadmapVertices_);
        count("roadmap edges", roadmapEdges_);
        count("clusters", clusters_);
        count("uvd checks", uvdChecks_);
        count("raw paths", rawPaths_);
        count("distinct paths", distinctPaths_);
        real("roadmap time ms", roadmapMs_);
        real("clustering time ms", clusteringMs_);
        real("path search time ms", pathSearchMs_);
        real("filtering time ms", filteringMs_);
    }

    CTopPRM::~CTopPRM()
    {
        release();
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
        resolution_ = settings_.uvdResolution > 0.0
                          ? settings_.uvdResolution
                          : si_->getStateValidityCheckingResolution() * si_->getMaximumExtent();
    }

    void CTopPRM::clear()
    {
        Planner::clear();
        release();
    }

    void CTopPRM::clearQuery()
    {
        // Everything CTopPRM builds belongs to one query (the roadmap is
        // sampled for it), so this frees as much as clear(). OMPL's own
        // Planner::clearQuery() would call clear(), hence no call to it.
        pis_.restart();
        release();
    }

    void CTopPRM::release()
    {
        run_.reset();
        paths_.clear();
        for (auto **s : {&start_, &goal_})
            if (*s != nullptr)
            {
                si_->freeState(*s);
                *s = nullptr;
            }
    }

    bool CTopPRM::acquireQuery(const ompl::base::PlannerTerminationCondition &ptc, ompl::base::PlannerStatus &failure)
    {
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
        return true;
    }

    ompl::base::PlannerStatus CTopPRM::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        ompl::base::PlannerStatus failure;
        if (!acquireQuery(ptc, failure))
            return failure;

        run_ = std::make_unique<Run>(si_);
        paths_.clear();
        CTopPRMStatistics stats;
        publish(stats);

        const unsigned int seed = settings_.seed != 0 ? settings_.seed : ompl::RNG().getLocalSeed();
        SeededSampler sampler(si_, seed);
        if (!sampler.repeatable())
            OMPL_WARN("%s: OMPL's own sampler draws the samples of this state space; runs will not repeat for a seed",
                      getName().c_str());
        const auto &objective = pdef_->getOptimizationObjective();
        const bool pathLength =
            !objective || dynamic_cast<const ompl::base::PathLengthOptimizationObjective *>(objective.get());
        if (pathLength && !sampler.setInformed(start_, goal_, settings_.ellipseRatio * si_->distance(start_, goal_)))
            OMPL_DEBUG("%s: uniform sampling (the informed ellipsoid needs an R^n space)", getName().c_str());

        // Roadmap.
        auto began = ompl::time::now();
        Roadmap &roadmap = run_->roadmap;
        roadmap.addVertex(start_);
        roadmap.addVertex(goal_);
        RoadmapBuilder builder(roadmap, sampler, {settings_.samples, settings_.neighbours, settings_.samplingAttempts});
        std::optional<RoadmapPath> shortest;
        for (unsigned int batch = settings_.samples - 2; !ptc; batch = settings_.samples)
        {
            builder.grow(batch, ptc);
            if ((shortest = shortestPath(roadmap, Roadmap::start, Roadmap::goal)))
                break;
            OMPL_DEBUG("%s: start and goal not connected with %zu vertices; growing the roadmap", getName().c_str(),
                       roadmap.vertexCount());
        }
        stats.roadmapVertices = roadmap.vertexCount();
        stats.roadmapEdges = roadmap.edgeCount();
        stats.roadmapMs = millisecondsSince(began);
        publish(stats);
        if (!shortest)
        {
            OMPL_INFORM("%s: no path in a roadmap of %zu vertices before the time ran out", getName().c_str(),
                        roadmap.vertexCount());
            return ompl::base::PlannerStatus::TIMEOUT;
        }

        // Clusters and the cluster graph.
        began = ompl::time::now();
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
        stats.rawPaths = raw.size();
        stats.pathSearchMs = millisecondsSince(began);
        publish(stats);

        // Shortening and filtering.
        began = ompl::time::now();
        paths_ = filterPaths(std::move(raw), {settings_.kappaS, resolution_}, ptc);
        if (paths_.empty())
        {
            OMPL_INFORM("%s: no distinct path finished; returning the roadmap's shortest path", getName().c_str());
            const auto path = toPath(roadmap, *shortest);
            paths_.push_back(ptc ? path : shortenPath(path, resolution_, ptc));
        }
        stats.distinctPaths = paths_.size();
        stats.filteringMs = millisecondsSince(began);
        publish(stats);

        for (const auto &p : paths_)
            pdef_->addSolutionPath(std::make_shared<ompl::geometric::PathGeometric>(p), false, 0.0, getName());
        OMPL_INFORM("%s: %zu distinct paths (%zu candidates, %zu clusters, %zu roadmap vertices)", getName().c_str(),
                    stats.distinctPaths, stats.rawPaths, stats.clusters, stats.roadmapVertices);
        return ompl::base::PlannerStatus::EXACT_SOLUTION;
    }

    void CTopPRM::publish(const CTopPRMStatistics &s)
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

    CTopPRMStatistics CTopPRM::statistics() const
    {
        CTopPRMStatistics s;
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

    void CTopPRM::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        if (!run_)
            return;
        const auto &roadmap = run_->roadmap;
        const auto &clustering = run_->clustering;
        auto tag = [&](Vertex v) { return v < clustering.cluster.size() ? clustering.cluster[v] : -1; };
        for (Vertex v = 0; v < roadmap.vertexCount(); ++v)
        {
            const ompl::base::PlannerDataVertex vertex(roadmap.state(v), tag(v));
            if (v == Roadmap::start)
                data.addStartVertex(vertex);
            else if (v == Roadmap::goal)
                data.addGoalVertex(vertex);
            else
                data.addVertex(vertex);
        }
        const auto &g = roadmap.graph();
        for (const auto e : boost::make_iterator_range(boost::edges(g)))
        {
            const auto u = static_cast<unsigned int>(boost::source(e, g));
            const auto v = static_cast<unsigned int>(boost::target(e, g));
            const ompl::base::Cost cost(g[e].length);
            data.addEdge(u, v, ompl::base::PlannerDataEdge(), cost);
            data.addEdge(v, u, ompl::base::PlannerDataEdge(), cost);
        }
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
