#pragma once

#include "pipeline/PathGraph.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <boost/graph/adjacency_list.hpp>

#include <vector>

namespace ctopprm
{
    /// The roadmap of visibility PRMs (Simeon et al. 2000): guards that see
    /// no other guard and connectors that each join guards they see, from the
    /// start and the goal guard on. Owns its states.
    class VisibilityGraph
    {
    public:
        struct VertexData
        {
            ompl::base::State *state{nullptr};
            bool guard{false};
        };
        using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, VertexData>;
        using Vertex = Graph::vertex_descriptor;

        VisibilityGraph(ompl::base::SpaceInformationPtr si, const ompl::base::State *start,
                        const ompl::base::State *goal);
        ~VisibilityGraph();
        VisibilityGraph(const VisibilityGraph &) = delete;
        VisibilityGraph &operator=(const VisibilityGraph &) = delete;

        Vertex addGuard(const ompl::base::State *state);
        /// A connector joined to each of \p guards.
        Vertex addConnector(const ompl::base::State *state, const std::vector<Vertex> &guards);
        /// Moves connector \p connector to \p state, keeping its edges.
        void moveConnector(Vertex connector, const ompl::base::State *state);

        /// The guards \p state sees (a free straight motion), in index order,
        /// at most \p limit of them.
        std::vector<Vertex> visibleGuards(const ompl::base::State *state, std::size_t limit) const;
        /// Connectors adjacent to both \p a and \p b.
        std::vector<Vertex> commonConnectors(Vertex a, Vertex b) const;
        /// The path a - via - b.
        ompl::geometric::PathGeometric detour(Vertex a, const ompl::base::State *via, Vertex b) const;

        Vertex start() const { return start_; }
        Vertex goal() const { return goal_; }
        /// Whether the start and the goal guard are in one component.
        bool connectsQuery() const;
        const Graph &graph() const { return graph_; }
        const ompl::base::SpaceInformationPtr &spaceInformation() const { return si_; }
        const ompl::base::State *state(Vertex v) const { return graph_[v].state; }
        std::size_t guardCount() const;

        /// The same graph with straight-motion edges, for the path search.
        PathGraph toPathGraph() const;

        /// Adds the graph to \p data: guards tagged 1, connectors 0.
        void addTo(ompl::base::PlannerData &data) const;

    private:
        ompl::base::SpaceInformationPtr si_;
        Graph graph_;
        Vertex start_;
        Vertex goal_;
    };
} // namespace ctopprm
