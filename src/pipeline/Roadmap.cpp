#include "pipeline/Roadmap.h"

#include "pipeline/Capacity.h"
#include "pipeline/CheckCounts.h"
#include "pipeline/NeighbourIndex.h"
#include "pipeline/PeriodicCheck.h"

#include "pipeline/SeededSampler.h"

#include <ompl/util/Console.h>

#include <boost/graph/dijkstra_shortest_paths_no_color_map.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ctopprm
{
    Roadmap::Roadmap(ompl::base::SpaceInformationPtr si, const ompl::base::State *start, const ompl::base::State *goal)
        : si_(std::move(si)), states_(si_), distance_(*si_)
    {
        start_ = addVertex(start);
        goal_ = addVertex(goal);
    }

    Vertex Roadmap::addVertex(const ompl::base::State *state)
    {
        const Vertex v = boost::add_vertex(RoadmapVertex{states_.copy(state)}, graph_);
        // A list that grew from empty to a vertex's degree reallocated about
        // log2(degree) times.
        graph_.m_vertices[v].m_out_edges.reserve(expectedDegree_);
        return v;
    }

    void Roadmap::reserve(std::size_t vertices, std::size_t edges)
    {
        // Boost.Graph offers no reserve; m_vertices and m_edges are the public
        // vertex and edge vectors of its vecS graphs.
        states_.reserve(vertices);
        reserveMore(graph_.m_vertices, vertices);
        reserveMore(graph_.m_edges, edges);
        if (vertices > 0)
            expectedDegree_ = 2 * edges / vertices;
    }

    void Roadmap::addEdge(Vertex u, Vertex v)
    {
        boost::add_edge(u, v, RoadmapEdge{distance_(state(u), state(v))}, graph_);
    }

    namespace
    {
        struct SearchInterrupted
        {};
        struct TargetSettled
        {};

        /// Ends a Dijkstra by exception, Boost.Graph's way to stop a search
        /// early: when the termination condition fires, or when the target is
        /// settled, its distance and its path then final (on windows-1-3-1 a
        /// search of the whole roadmap was a tenth of the roadmap stage).
        class StopAtTarget : public boost::default_dijkstra_visitor
        {
        public:
            StopAtTarget(PeriodicCheck &stop, Vertex target) : stop_(&stop), target_(target) {}
            template <typename V, typename G> void examine_vertex(V v, const G &)
            {
                if (v == target_)
                    throw TargetSettled{};
                if (stop_->fired())
                    throw SearchInterrupted{};
            }

        private:
            PeriodicCheck *stop_;
            Vertex target_;
        };
    } // namespace

    std::optional<RoadmapPath> shortestPath(const Roadmap &roadmap, Vertex from, Vertex to,
                                            const ompl::base::PlannerTerminationCondition &ptc,
                                            const std::vector<bool> *blocked)
    {
        const auto &g = roadmap.graph();
        std::vector<Vertex> parent(boost::num_vertices(g));
        std::vector<double> distance(boost::num_vertices(g));
        auto isBlocked = [&](Vertex v) { return blocked != nullptr && v != from && v != to && (*blocked)[v]; };
        const auto weight =
            boost::make_function_property_map<RoadmapGraph::edge_descriptor>([&](RoadmapGraph::edge_descriptor e) {
                return isBlocked(boost::source(e, g)) || isBlocked(boost::target(e, g))
                           ? std::numeric_limits<double>::infinity()
                           : g[e].length;
            });
        PeriodicCheck stop(ptc, 256);
        // Without a colour map: a vertex is unseen while its distance is
        // infinite, so there is no map to fill and read (windows-1-3-1's
        // search 0.072 -> 0.053 ms, the same paths).
        try
        {
            boost::dijkstra_shortest_paths_no_color_map(g, from,
                                                        boost::predecessor_map(parent.data())
                                                            .distance_map(distance.data())
                                                            .weight_map(weight)
                                                            .visitor(StopAtTarget(stop, to)));
        }
        catch (const SearchInterrupted &)
        {
            return std::nullopt;
        }
        catch (const TargetSettled &)
        {}
        if (to != from && parent[to] == to)
            return std::nullopt;
        RoadmapPath path;
        path.length = distance[to];
        for (Vertex v = to; v != from; v = parent[v])
            path.vertices.push_back(v);
        path.vertices.push_back(from);
        std::reverse(path.vertices.begin(), path.vertices.end());
        return path;
    }

    struct RoadmapBuilder::Neighbours
    {
        explicit Neighbours(const Roadmap &roadmap) : index(roadmap) {}

        NeighbourIndex index;
        /// The neighbours each joined vertex tried, vertex v's at
        /// tried[triedStart[v] .. triedStart[v + 1]). Vertices join in index
        /// order, so the motion v-n with n < v was checked exactly when v is
        /// among n's: k entries a vertex instead of a tree node a motion, in
        /// one array (a list a vertex was an allocation and a free each).
        std::vector<Vertex> tried;
        std::vector<std::size_t> triedStart{0};
        std::vector<Vertex> near; ///< the vertex joining's k nearest

        bool triedBefore(Vertex n, Vertex v) const
        {
            const auto first = tried.begin() + static_cast<std::ptrdiff_t>(triedStart[n]);
            const auto last = tried.begin() + static_cast<std::ptrdiff_t>(triedStart[n + 1]);
            return std::find(first, last, v) != last;
        }
    };

    RoadmapBuilder::RoadmapBuilder(Roadmap &roadmap, SeededSampler &sampler, const RoadmapSettings &settings)
        : roadmap_(roadmap), sampler_(sampler), settings_(settings), neighbours_(std::make_unique<Neighbours>(roadmap))
    {
        for (Vertex v = 0; v < roadmap_.vertexCount(); ++v)
            neighbours_->index.add(v);
    }

    RoadmapBuilder::~RoadmapBuilder() = default;

    unsigned int RoadmapBuilder::grow(unsigned int count, const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto &si = roadmap_.spaceInformation();
        const Vertex first = roadmap_.vertexCount();
        ompl::base::State *candidate = si->allocState();
        auto budget = static_cast<unsigned long long>(count) * settings_.samplingAttempts;
        // Reserved, not filled: the pages of a large roadmap's storage are
        // touched one vertex at a time, so no resize or reallocation of
        // hundreds of thousands of entries keeps the termination condition
        // waiting (15 ms at 500,000 vertices).
        roadmap_.reserve(count, static_cast<std::size_t>(count) * settings_.neighbours);
        neighbours_->index.reserve(count);
        auto &neighbours = *neighbours_;
        reserveMore(neighbours.tried, static_cast<std::size_t>(count) * (settings_.neighbours + 1));
        reserveMore(neighbours.triedStart, count);
        // Uniform samples first, then the bridges, then uniform ones for the
        // bridges the tests did not find.
        const auto &bridges = settings_.bridges;
        const auto bridgeCount = static_cast<unsigned int>(bridges.share * count);
        auto bridgeBudget = static_cast<unsigned long long>(count) * bridges.attempts;
        const double deviation = bridges.scale * std::pow(sampler_.regionMeasure() / std::max(1u, settings_.samples),
                                                          1.0 / std::max(1u, si->getStateDimension()));
        PeriodicCheck stop(ptc, 32);
        auto wanted = [&](unsigned int n) { return roadmap_.vertexCount() - first < n; };
        auto addUniform = [&](unsigned int until) {
            while (wanted(until) && sampleValid(sampler_, *si, candidate, budget, stop))
                neighbours_->index.add(roadmap_.addVertex(candidate));
        };
        addUniform(count - bridgeCount);
        while (bridgeCount > 0 && wanted(count) &&
               sampleBridge(sampler_, *si, candidate, deviation, bridgeBudget, stop))
            neighbours_->index.add(roadmap_.addVertex(candidate));
        addUniform(count);
        si->freeState(candidate);

        // Every vertex not yet joined tries its k nearest, so the first batch
        // joins each sample (start and goal too) to its own nearest neighbours
        // as the paper's roadmap does. A join takes about a microsecond: ptc
        // is asked every so many, as during the draws.
        for (; joined_ < roadmap_.vertexCount() && !stop.fired(); ++joined_)
        {
            const Vertex v = joined_;
            auto &near = neighbours.near;
            neighbours.index.nearestK(v, settings_.neighbours + 1, near);
            near.erase(std::remove(near.begin(), near.end(), v), near.end());
            for (Vertex n : near)
            {
                if (n < v && neighbours.triedBefore(n, v))
                    continue;
                if (countedCheckMotion(*si, roadmap_.state(v), roadmap_.state(n)))
                    roadmap_.addEdge(v, n);
            }
            neighbours.tried.insert(neighbours.tried.end(), near.begin(), near.end());
            neighbours.triedStart.push_back(neighbours.tried.size());
        }
        return static_cast<unsigned int>(roadmap_.vertexCount() - first);
    }

    ompl::geometric::PathGeometric toPath(const Roadmap &roadmap, const std::vector<Vertex> &vertices)
    {
        ompl::geometric::PathGeometric result(roadmap.spaceInformation());
        result.getStates().reserve(vertices.size());
        for (Vertex v : vertices)
            result.append(roadmap.state(v));
        return result;
    }

    ompl::geometric::PathGeometric toPath(const Roadmap &roadmap, const RoadmapPath &path)
    {
        return toPath(roadmap, path.vertices);
    }

    RoadmapPathView::RoadmapPathView(const Roadmap &roadmap, const std::vector<Vertex> &vertices)
        : path_(roadmap.spaceInformation())
    {
        auto &states = path_.getStates();
        states.reserve(vertices.size());
        for (Vertex v : vertices)
            states.push_back(const_cast<ompl::base::State *>(roadmap.state(v)));
    }

    std::optional<RoadmapPath> buildConnectedRoadmap(Roadmap &roadmap, SeededSampler &sampler,
                                                     const RoadmapSettings &settings,
                                                     const ompl::base::PlannerTerminationCondition &ptc)
    {
        RoadmapBuilder builder(roadmap, sampler, settings);
        return buildConnectedRoadmap(builder, roadmap, settings, ptc);
    }

    std::optional<RoadmapPath> buildConnectedRoadmap(RoadmapBuilder &builder, const Roadmap &roadmap,
                                                     const RoadmapSettings &settings,
                                                     const ompl::base::PlannerTerminationCondition &ptc)
    {
        std::optional<RoadmapPath> shortest;
        for (unsigned int batch = settings.samples - 2; !ptc && !shortest; batch = settings.samples)
        {
            builder.grow(batch, ptc);
            // A search of a large roadmap takes a while: not after the time is up.
            if (ptc)
                break;
            shortest = shortestPath(roadmap, roadmap.start(), roadmap.goal(), ptc);
            if (!shortest)
                OMPL_DEBUG("roadmap: start and goal not connected with %zu vertices; growing it",
                           roadmap.vertexCount());
        }
        return shortest;
    }

    bool QueryRoadmap::build(SeededSampler &sampler, const RoadmapSettings &settings,
                             const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &statistics)
    {
        builder_ = std::make_unique<RoadmapBuilder>(roadmap, sampler, settings);
        shortest = buildConnectedRoadmap(*builder_, roadmap, settings, ptc);
        report(statistics);
        return shortest.has_value();
    }

    bool QueryRoadmap::grow(unsigned int count, const ompl::base::PlannerTerminationCondition &ptc,
                            PlannerStatistics &statistics)
    {
        if (!builder_ || builder_->grow(count, ptc) == 0)
            return false;
        report(statistics);
        auto path = ctopprm::shortestPath(roadmap, roadmap.start(), roadmap.goal(), ptc);
        // Interrupted, it says nothing of the grown roadmap: keep the last one.
        if (ptc)
            return false;
        shortest = std::move(path);
        return true;
    }

    void QueryRoadmap::report(PlannerStatistics &statistics) const
    {
        statistics.set(Statistic::roadmapVertices, static_cast<double>(roadmap.vertexCount()));
        statistics.set(Statistic::roadmapEdges, static_cast<double>(roadmap.edgeCount()));
    }
} // namespace ctopprm
