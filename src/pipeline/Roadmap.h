#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <ctopprm/PlannerStatistics.h>

#include "pipeline/StateArena.h"
#include "pipeline/StateDistance.h"

#include <boost/graph/adjacency_list.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace ctopprm
{
    class SeededSampler;

    struct RoadmapVertex
    {
        ompl::base::State *state{nullptr};
    };

    struct RoadmapEdge
    {
        double length{0.0};
    };

    /// Undirected roadmap; vecS keeps vertex indices dense and the order of
    /// every iteration fixed, so results repeat for a seed. The edges too sit
    /// in a vector (the default list allocates a node per edge); the roadmap
    /// never removes one.
    using RoadmapGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, RoadmapVertex, RoadmapEdge,
                                               boost::no_property, boost::vecS>;
    using Vertex = RoadmapGraph::vertex_descriptor;

    /// The dense roadmap of one query, from its start and goal vertices on. Owns its states.
    class Roadmap
    {
    public:
        /// A roadmap of the two vertices \p start and \p goal (copied).
        Roadmap(ompl::base::SpaceInformationPtr si, const ompl::base::State *start, const ompl::base::State *goal);
        Roadmap(const Roadmap &) = delete;
        Roadmap &operator=(const Roadmap &) = delete;

        /// Adds a copy of \p state.
        Vertex addVertex(const ompl::base::State *state);
        /// Room for \p vertices more vertices and \p edges more edges, so adding
        /// them never moves the vertex or edge list: a move of a large roadmap
        /// in the middle of sampling or joining is a pause of many ms (131,000
        /// vertices: 15 ms, most of it page faults) that no termination
        /// condition can cut. Each vertex added from then on has room for the
        /// mean degree they make (2 edges / vertices).
        void reserve(std::size_t vertices, std::size_t edges);
        /// Adds an edge of the state-space length of u-v; the caller has checked the motion.
        void addEdge(Vertex u, Vertex v);

        Vertex start() const { return start_; }
        Vertex goal() const { return goal_; }
        const RoadmapGraph &graph() const { return graph_; }
        const ompl::base::State *state(Vertex v) const { return graph_[v].state; }
        std::size_t vertexCount() const { return boost::num_vertices(graph_); }
        std::size_t edgeCount() const { return boost::num_edges(graph_); }
        const ompl::base::SpaceInformationPtr &spaceInformation() const { return si_; }

    private:
        ompl::base::SpaceInformationPtr si_;
        StateArena states_;
        const StateDistance distance_; ///< an edge's length, to the bit si_->distance()'s
        RoadmapGraph graph_;
        std::size_t expectedDegree_{0}; ///< of a vertex added, from the last reserve()
        Vertex start_;
        Vertex goal_;
    };

    /// Shortest path between two vertices (Dijkstra) and its length.
    struct RoadmapPath
    {
        std::vector<Vertex> vertices;
        double length{0.0};
    };
    /// Vertices marked in \p blocked (when given) are left out, \p from and \p to
    /// excepted. Nothing when they are not connected or when \p ptc fired first.
    std::optional<RoadmapPath> shortestPath(const Roadmap &roadmap, Vertex from, Vertex to,
                                            const ompl::base::PlannerTerminationCondition &ptc,
                                            const std::vector<bool> *blocked = nullptr);

    /// The states of roadmap vertices \p vertices, in order, as an OMPL path.
    ompl::geometric::PathGeometric toPath(const Roadmap &roadmap, const std::vector<Vertex> &vertices);

    /// The states of \p path as an OMPL path.
    ompl::geometric::PathGeometric toPath(const Roadmap &roadmap, const RoadmapPath &path);

    /// The path through roadmap vertices, read-only, made of the roadmap's
    /// own states (none copied: the clustering reads thousands of such paths
    /// a solve only to shorten or test them); valid while the roadmap lives.
    class RoadmapPathView
    {
    public:
        RoadmapPathView(const Roadmap &roadmap, const std::vector<Vertex> &vertices);
        /// Empties the state list, so that the path frees none of the roadmap's.
        ~RoadmapPathView() { path_.getStates().clear(); }
        RoadmapPathView(const RoadmapPathView &) = delete;
        RoadmapPathView &operator=(const RoadmapPathView &) = delete;

        const ompl::geometric::PathGeometric &path() const { return path_; }

    private:
        ompl::geometric::PathGeometric path_;
    };

    /// What the roadmap stage needs of the planner's settings, filled by name.
    struct RoadmapSettings
    {
        unsigned int samples{};          ///< vertices wanted, start and goal included
        unsigned int neighbours{};       ///< k
        unsigned int samplingAttempts{}; ///< draws per wanted vertex
        /// Bridge-test samples (CTopPRMSettings::bridgeShare and the next
        /// two); none unless the planner asks for them.
        struct Bridges
        {
            double share{0.0};
            unsigned int attempts{0};
            double scale{1.0};
        } bridges;
    };

    /// The roadmap stage's settings from the fields of the same names of a
    /// planner's settings struct \p S.
    template <typename S> RoadmapSettings roadmapSettings(const S &settings)
    {
        RoadmapSettings roadmap;
        roadmap.samples = settings.samples;
        roadmap.neighbours = settings.neighbours;
        roadmap.samplingAttempts = settings.samplingAttempts;
        return roadmap;
    }

    /// Builds the dense roadmap of Algorithm 1, line 1: collision-free samples
    /// joined to their k nearest neighbours by free straight motions
    /// (si->checkMotion). Stops early when \p ptc fires.
    class RoadmapBuilder
    {
    public:
        RoadmapBuilder(Roadmap &roadmap, SeededSampler &sampler, const RoadmapSettings &settings);
        ~RoadmapBuilder();

        /// Adds up to \p count valid samples (up to settings.bridges.share of
        /// them from bridge tests), then connects each vertex not yet
        /// connected (at first the start and goal too) to its k nearest
        /// vertices. Returns the number of vertices added.
        unsigned int grow(unsigned int count, const ompl::base::PlannerTerminationCondition &ptc);

    private:
        struct Neighbours;

        Roadmap &roadmap_;
        SeededSampler &sampler_;
        RoadmapSettings settings_;
        std::unique_ptr<Neighbours> neighbours_;
        Vertex joined_{0}; ///< vertices below this index have tried their neighbours
    };

    /// The roadmap stage of CTopPRM and the blocking-spheres planner: the
    /// start, the goal and samples - 2 samples, grown by `samples` more
    /// vertices at a time until start and goal are connected. Returns the
    /// shortest start-goal path, or nothing when \p ptc fired first.
    std::optional<RoadmapPath> buildConnectedRoadmap(Roadmap &roadmap, SeededSampler &sampler,
                                                     const RoadmapSettings &settings,
                                                     const ompl::base::PlannerTerminationCondition &ptc);

    /// buildConnectedRoadmap() with a builder of the caller's, which can grow the roadmap further.
    std::optional<RoadmapPath> buildConnectedRoadmap(RoadmapBuilder &builder, const Roadmap &roadmap,
                                                     const RoadmapSettings &settings,
                                                     const ompl::base::PlannerTerminationCondition &ptc);

    /// The dense roadmap of CTopPRM and the blocking-spheres planner for one
    /// query, with its shortest start-goal path once it has one.
    struct QueryRoadmap
    {
        QueryRoadmap(const ompl::base::SpaceInformationPtr &si, const ompl::base::State *start,
                     const ompl::base::State *goal)
            : roadmap(si, start, goal)
        {}

        /// buildConnectedRoadmap(), its size reported into \p statistics; true once connected.
        bool build(SeededSampler &sampler, const RoadmapSettings &settings,
                   const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &statistics);
        /// Adds up to \p count more vertices with the builder of build()
        /// (within the same solve: it draws from that solve's sampler) and
        /// finds the shortest path anew. False when no vertex was added.
        bool grow(unsigned int count, const ompl::base::PlannerTerminationCondition &ptc,
                  PlannerStatistics &statistics);
        /// The shortest start-goal path as an OMPL path; build() must have returned true.
        ompl::geometric::PathGeometric shortestPath() const { return toPath(roadmap, *shortest); }

        Roadmap roadmap;
        std::optional<RoadmapPath> shortest;

    private:
        void report(PlannerStatistics &statistics) const;

        std::unique_ptr<RoadmapBuilder> builder_;
    };
} // namespace ctopprm
