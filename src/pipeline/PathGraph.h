#pragma once

#include <ctopprm/RawPaths.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <boost/graph/adjacency_list.hpp>

#include <ompl/base/ScopedState.h>

#include <memory>
#include <vector>

namespace ctopprm
{
    /// An edge of a path graph: a path between its two vertices.
    struct PathGraphEdge
    {
        /// From the lower vertex index to the higher.
        std::shared_ptr<const ompl::geometric::PathGeometric> path;
        double length{0.0};
        /// Where the regions of the two vertices meet (CTopPRM: the middle of
        /// the bridge between two clusters); none for a plain edge.
        std::shared_ptr<const ompl::base::ScopedState<>> portal;
    };

    /// A graph whose edges are paths of the state space, searched for
    /// start-goal paths: CTopPRM's cluster graph, the visibility planners'
    /// guard-connector graph.
    struct PathGraph
    {
        using Graph =
            boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, PathGraphEdge>;

        Graph graph;
        std::size_t start{0};
        std::size_t goal{0};
        /// With portals on every edge: the query's states, so that the search
        /// measures a path as the polyline start - portals - goal.
        const ompl::base::State *startState{nullptr};
        const ompl::base::State *goalState{nullptr};
        ompl::base::SpaceInformationPtr si;
    };

    /// A start-goal path of a path graph, as vertex indices, and its length.
    struct GraphPath
    {
        std::vector<std::size_t> vertices;
        double length{0.0};
    };

    /// Which start-goal paths findGraphPaths() returns.
    enum class Revisits
    {
        /// The simple paths, as the paper's search.
        none,
        /// The simple paths, then those that pass one vertex twice through four
        /// different edges, until maxPaths in all. A cluster that spans a
        /// narrow passage (a window) touches both its sides, and a way round
        /// through another passage then leaves and re-enters it: no simple
        /// path of the cluster graph has that class (docs/algorithm.md).
        one
    };

    /// findDistinctPaths of Algorithm 1: a search for the paths (as \p
    /// revisits says) from \p graph's start to its goal no longer than \p
    /// maxLength, shortest first (best first, A* with the straight distance
    /// to the goal where the graph has portals, where the paper searches depth
    /// first: a cap of maxPaths then keeps the shortest paths rather than those
    /// of the first branches; docs/algorithm.md). A path's visited set is its
    /// own, so a vertex is reused on other paths; reaching the goal ends a
    /// path; every hop's length is counted, the last one included. A graph with portals measures a path
    /// by the polyline from its start state through the portals of its edges
    /// to its goal state: nearer the length of the path once shortened than
    /// the sum of the edge paths, which detour through every vertex (every
    /// centroid). start != goal. Stops after \p maxPaths paths or when \p ptc
    /// fires.
    std::vector<GraphPath> findGraphPaths(const PathGraph &graph, double maxLength, std::size_t maxPaths,
                                          Revisits revisits, const ompl::base::PlannerTerminationCondition &ptc);

    /// The state-space paths of \p graphPaths, in their order, each its
    /// edges' paths joined end to end (one copy of each vertex between two):
    /// views of the edges' states, which they keep alive.
    RawPaths assemblePaths(const ompl::base::SpaceInformationPtr &si, const PathGraph &graph,
                           const std::vector<GraphPath> &graphPaths);
} // namespace ctopprm
