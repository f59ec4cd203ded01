// Where the time goes: each stage of CTopPRM on windows 1-3-1, the
// building and a world of pillars outside the paper (benchmarks/worlds),
// and a single state and motion check of each validator.

#include "clustering/CentroidSelection.h"
#include "clustering/ClusterGraph.h"
#include "clustering/ConnectionPaths.h"
#include "pipeline/CheckCounts.h"
#include "pipeline/Deformation.h"
#include "pipeline/NeighbourIndex.h"
#include "pipeline/PathFiltering.h"
#include "pipeline/PathGraph.h"
#include "pipeline/Roadmap.h"
#include "pipeline/SeededSampler.h"
#include "pipeline/StatePool.h"

#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <memory>
#include <string>

using namespace ctopprm;

namespace
{
    const auto never = ompl::base::plannerNonTerminatingCondition();

    /// Everything a stage needs, built once per scene: a roadmap, its
    /// clustering, the cluster graph and the raw paths.
    struct Stages
    {
        scene::Scene scene;
        scene::SceneSpace space;
        CTopPRMSettings settings;
        double resolution;
        PlannerStatistics statistics;
        std::unique_ptr<Roadmap> roadmap;
        std::optional<RoadmapPath> shortest;
        std::unique_ptr<ConnectionPaths> paths;
        Clustering clustering;
        PathGraph graph;
        RawPaths raw;
        std::vector<ompl::geometric::PathGeometric> distinct;
        ompl::base::State *start;
        ompl::base::State *goal;
        std::vector<std::unique_ptr<Roadmap>> seeded; ///< roadmaps()

        explicit Stages(const std::string &file)
            : scene(scene::loadScene(file))
            , space(scene::makeSceneSpace(scene, scene::MotionCheck::SweptSphere))
            , settings(querySettings(scene))
            , resolution(scene.resolution)
        {
            start = point(scene.defaultQuery().start);
            goal = point(scene.defaultQuery().goal);
            roadmap = build(1);
            shortest = shortestPath(*roadmap, roadmap->start(), roadmap->goal(), never);
            paths = std::make_unique<ConnectionPaths>(*roadmap, resolution, statistics);
            clustering = refineClusters(*roadmap, *paths, refinementSettings(settings), never);
            graph = buildClusterGraph(*roadmap, clustering, findConnections(roadmap->graph(), clustering, never),
                                      *paths, never);
            raw = assemblePaths(space.si, graph, search());
            distinct = filterPaths(raw.paths(), filterSettings(), never, statistics);
        }
        ~Stages()
        {
            space.si->freeState(start);
            space.si->freeState(goal);
        }

        ompl::base::State *point(const Eigen::Vector3d &p) const
        {
            auto *s = space.si->allocState();
            for (unsigned int i = 0; i < scene.dimension(); ++i)
                s->as<ompl::base::RealVectorStateSpace::StateType>()->values[i] = p[i];
            return s;
        }

        std::unique_ptr<Roadmap> build(unsigned int seed) const
        {
            auto r = std::make_unique<Roadmap>(space.si, start, goal);
            SeededSampler sampler(space.si, seed);
            sampler.setInformed(start, goal, settings.ellipseRatio * space.si->distance(start, goal));
            buildConnectedRoadmap(*r, sampler, roadmapSettings(settings), never);
            return r;
        }

        /// Roadmaps of seeds 1 to 16, built when first asked. A benchmark
        /// that repeats one roadmap's queries times what the branch
        /// predictor learnt of them: the neighbour search of one roadmap
        /// 0.079 ms an iteration, of sixteen in turn 0.26 ms, as a solve
        /// measures it (docs/benchmarks.md, "Session 26").
        const std::vector<std::unique_ptr<Roadmap>> &roadmaps()
        {
            if (seeded.empty())
                for (unsigned int seed = 1; seed <= 16; ++seed)
                    seeded.push_back(build(seed));
            return seeded;
        }

        std::vector<GraphPath> search() const
        {
            return findGraphPaths(graph, settings.kappaP * shortest->length, settings.maxRawPaths,
                                  settings.clusterRevisits != 0 ? Revisits::one : Revisits::none, never);
        }

        FilterSettings filterSettings() const
        {
            FilterSettings filter;
            filter.kappaS = settings.kappaS;
            filter.uvdResolution = resolution;
            return filter;
        }

        static CTopPRMSettings querySettings(const scene::Scene &scene)
        {
            CTopPRMSettings s;
            setKnownSettings(s, scene.defaultQuery().settings);
            return s;
        }
    };

    Stages &stages(const std::string &file)
    {
        static std::map<std::string, std::unique_ptr<Stages>> cache;
        auto &entry = cache[file];
        if (!entry)
            entry = std::make_unique<Stages>(file);
        return *entry;
    }

    /// The scene of a benchmark's first argument: two of the paper's, and
    /// a world outside it whose checks meet cylinders' tops and bottoms.
    std::string sceneFile(const benchmark::State &state)
    {
        switch (state.range(0))
        {
        case 0:
            return std::string(CTOPPRM_SCENES_DIR) + "/windows-1-3-1.yaml";
        case 1:
            return std::string(CTOPPRM_SCENES_DIR) + "/building.yaml";
        default:
            return std::string(CTOPPRM_WORLDS_DIR) + "/pillars.yaml";
        }
    }

    /// Reports the state, motion and hull checks per iteration made since \p before.
    void reportChecks(benchmark::State &state, const CheckCounts &before)
    {
        const CheckCounts &now = threadCheckCounts();
        state.counters["state checks"] =
            benchmark::Counter(static_cast<double>(now.states - before.states), benchmark::Counter::kAvgIterations);
        state.counters["motion checks"] =
            benchmark::Counter(static_cast<double>(now.motions - before.motions), benchmark::Counter::kAvgIterations);
        state.counters["hull checks"] =
            benchmark::Counter(static_cast<double>(now.hulls - before.hulls), benchmark::Counter::kAvgIterations);
    }

    void Roadmap_(benchmark::State &state)
    {
        auto &s = stages(sceneFile(state));
        unsigned int seed = 1;
        const CheckCounts before = threadCheckCounts();
        for (auto _ : state)
            benchmark::DoNotOptimize(s.build(seed++));
        reportChecks(state, before);
    }

    /// The roadmap's neighbour search alone: every vertex of the built
    /// roadmap indexed, then each one's k nearest, as the roadmap's join asks.
    void Neighbours(benchmark::State &state)
    {
        auto &s = stages(sceneFile(state));
        const auto &roadmaps = s.roadmaps();
        std::vector<Vertex> near;
        std::size_t next = 0;
        for (auto _ : state)
        {
            const Roadmap &roadmap = *roadmaps[next++ % roadmaps.size()];
            NeighbourIndex index(roadmap);
            for (Vertex v = 0; v < roadmap.vertexCount(); ++v)
                index.add(v);
            for (Vertex v = 0; v < roadmap.vertexCount(); ++v)
                index.nearestK(v, s.settings.neighbours + 1, near);
            benchmark::DoNotOptimize(near.data());
        }
        state.counters["vertices"] = static_cast<double>(s.roadmap->vertexCount());
    }

    void Clustering_(benchmark::State &state)
    {
        auto &s = stages(sceneFile(state));
        const CheckCounts before = threadCheckCounts();
        for (auto _ : state)
        {
            ConnectionPaths fresh(*s.roadmap, s.resolution, s.statistics);
            benchmark::DoNotOptimize(refineClusters(*s.roadmap, fresh, refinementSettings(s.settings), never));
        }
        reportChecks(state, before);
    }

    void UVDCheck(benchmark::State &state)
    {
        auto &s = stages(sceneFile(state));
        if (s.distinct.size() < 2)
        {
            state.SkipWithError("fewer than two distinct paths");
            return;
        }
        // Two distinct classes (blocked early, coarse to fine) and one path against itself (every segment).
        const bool same = state.range(1) == 1;
        const auto &a = s.distinct[0];
        const auto &b = same ? s.distinct[0] : s.distinct[1];
        // The scratch states kept from check to check, as the filtering keeps them.
        StatePool pool(a.getSpaceInformation());
        const CheckCounts before = threadCheckCounts();
        for (auto _ : state)
            benchmark::DoNotOptimize(uvdDeformable(a, b, s.resolution, never, pool));
        reportChecks(state, before);
    }

    void PathSearch_(benchmark::State &state)
    {
        auto &s = stages(sceneFile(state));
        const CheckCounts before = threadCheckCounts();
        for (auto _ : state)
            benchmark::DoNotOptimize(s.search());
        reportChecks(state, before);
    }

    void Filtering(benchmark::State &state)
    {
        auto &s = stages(sceneFile(state));
        const CheckCounts before = threadCheckCounts();
        for (auto _ : state)
            benchmark::DoNotOptimize(filterPaths(s.raw.paths(), s.filterSettings(), never, s.statistics));
        state.counters["raw paths"] = static_cast<double>(s.raw.size());
        reportChecks(state, before);
    }

    void StateCheck(benchmark::State &state)
    {
        auto &s = stages(sceneFile(state));
        std::vector<const ompl::base::State *> states;
        for (const auto &roadmap : s.roadmaps())
            for (Vertex v = 0; v < roadmap->vertexCount(); ++v)
                states.push_back(roadmap->state(v));
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(s.space.si->isValid(states[i++ % states.size()]));
    }

    void MotionCheck(benchmark::State &state)
    {
        auto &s = stages(sceneFile(state));
        const auto validator = state.range(1) == 0 ? scene::MotionCheck::SweptSphere : scene::MotionCheck::Discrete;
        const auto space = scene::makeSceneSpace(s.scene, validator);
        // The roadmaps' own edges: typical lengths, all free, so each is checked in full.
        std::vector<std::pair<const ompl::base::State *, const ompl::base::State *>> motions;
        for (const auto &roadmap : s.roadmaps())
            for (const auto e : boost::make_iterator_range(boost::edges(roadmap->graph())))
                motions.emplace_back(roadmap->state(boost::source(e, roadmap->graph())),
                                     roadmap->state(boost::target(e, roadmap->graph())));
        std::size_t i = 0;
        for (auto _ : state)
        {
            const auto &[a, b] = motions[i++ % motions.size()];
            benchmark::DoNotOptimize(space.si->checkMotion(a, b));
        }
    }

    /// A hull certificate (HullValidator) of the triangle of two roadmap
    /// edges that meet: the kind of fan the pull puts to it, certified or not.
    void HullCheck(benchmark::State &state)
    {
        auto &s = stages(sceneFile(state));
        const auto space = scene::makeSceneSpace(s.scene, scene::MotionCheck::SweptSphere);
        const auto *hulls = hullValidatorOf(*space.si);
        if (hulls == nullptr)
        {
            state.SkipWithError("the swept-sphere validator is no HullValidator");
            return;
        }
        const auto &g = s.roadmap->graph();
        std::vector<std::array<const ompl::base::State *, 3>> triangles;
        for (const auto v : boost::make_iterator_range(boost::vertices(g)))
        {
            const ompl::base::State *previous = nullptr;
            for (const auto u : boost::make_iterator_range(boost::adjacent_vertices(v, g)))
            {
                if (previous != nullptr)
                    triangles.push_back({previous, s.roadmap->state(v), s.roadmap->state(u)});
                previous = s.roadmap->state(u);
            }
        }
        std::size_t i = 0;
        std::size_t certified = 0;
        for (auto _ : state)
        {
            const bool shown = hulls->checkHull(triangles[i++ % triangles.size()].data(), 3);
            certified += shown ? 1 : 0;
            benchmark::DoNotOptimize(shown);
        }
        state.counters["certified"] =
            benchmark::Counter(static_cast<double>(certified) / static_cast<double>(std::max<std::size_t>(i, 1)));
    }
} // namespace

BENCHMARK(Roadmap_)->Name("Roadmap")->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(Neighbours)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(Clustering_)->Name("Clustering")->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(UVDCheck)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(PathSearch_)->Name("PathSearch")->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(Filtering)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(StateCheck)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(MotionCheck)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(HullCheck)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
