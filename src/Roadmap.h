#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <ctopprm/MultiPathPlanner.h>

#include <boost/graph/adjacency_list.hpp>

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
    /// every iteration fixed, so results repeat for a seed.
    using RoadmapGraph =
        boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, RoadmapVertex, RoadmapEdge>;
    using Vertex = RoadmapGraph::vertex_descriptor;

    /// The dense roadmap: vertex 0 is the start, vertex 1 the goal. Owns its states.
    class Roadmap
    {
    public:
        static constexpr Vertex start = 0;
        static constexpr Vertex goal = 1;

        explicit Roadmap(ompl::base::SpaceInformationPtr si);
        ~Roadmap();
        Roadmap(const Roadmap &) = delete;
        Roadmap &operator=(const Roadmap &) = delete;

        /// Adds a copy of \p state.
        Vertex addVertex(const ompl::base::State *state);
        /// Adds an edge of the state-space length of u-v; the caller has checked the motion.
        void addEdge(Vertex u, Vertex v);

        const RoadmapGraph &graph() const { return graph_; }
        const ompl::base::State *state(Vertex v) const { return graph_[v].state; }
        std::size_t vertexCount() const { return boost::num_vertices(graph_); }
        std::size_t edgeCount() const { return boost::num_edges(graph_); }
        const ompl::base::SpaceInformationPtr &spaceInformation() const { return si_; }

    private:
        ompl::base::SpaceInformationPtr si_;
        RoadmapGraph graph_;
    };

    /// Shortest path between two vertices (Dijkstra) and its length.
    struct RoadmapPath
    {
        std::vector<Vertex> vertices;
        double length{0.0};
    };
    /// Vertices marked in \p blocked (when given) are left out, \p from and \p to excepted.
    std::optional<RoadmapPath> shortestPath(const Roadmap &roadmap, Vertex from, Vertex to,
                                            const std::vector<bool> *blocked = nullptr);

    /// The states of \p path as an OMPL path.
    ompl::geometric::PathGeometric toPath(const Roadmap &roadmap, const RoadmapPath &path);

    /// Settings of the roadmap stage.
    struct RoadmapSettings
    {
        unsigned int samples{500};          ///< vertices wanted, start and goal included
        unsigned int neighbours{13};        ///< k
        unsigned int samplingAttempts{100}; ///< draws per wanted vertex
    };

    /// Builds the dense roadmap of Algorithm 1, line 1: collision-free samples
    /// joined to their k nearest neighbours by free straight motions
    /// (si->checkMotion). Stops early when \p ptc fires.
    class RoadmapBuilder
    {
    public:
        RoadmapBuilder(Roadmap &roadmap, SeededSampler &sampler, const RoadmapSettings &settings);
        ~RoadmapBuilder();

        /// Adds up to \p count valid samples, then connects each vertex not yet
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

    /// The roadmap stage of CTopPRM and the blocking-spheres planner: \p start
    /// (vertex 0), \p goal (vertex 1) and samples - 2 samples, grown by
    /// `samples` more vertices at a time until start and goal are connected.
    /// Returns the shortest path, or nothing when \p ptc fired first.
    /// Its size and time go into \p stats.
    std::optional<RoadmapPath> buildConnectedRoadmap(Roadmap &roadmap, const ompl::base::State *start,
                                                     const ompl::base::State *goal, SeededSampler &sampler,
                                                     const RoadmapSettings &settings,
                                                     const ompl::base::PlannerTerminationCondition &ptc,
                                                     PlannerStatistics &stats);
} // namespace ctopprm
