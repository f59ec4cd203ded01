#pragma once

#include <ompl/base/PlannerData.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/range/iterator_range.hpp>

namespace ctopprm
{
    /// Adds an undirected Boost graph with vertex indices 0..n-1 to \p data,
    /// keeping the indices when \p data is empty: each vertex with the state
    /// \p stateOf(v) and tag \p tagOf(v), \p start and \p goal marked as
    /// such, each edge both ways with cost \p lengthOf(e).
    /// The graph's functions are found by argument-dependent lookup, so the
    /// graph's own header may come after this one.
    template <typename Graph, typename StateOf, typename TagOf, typename LengthOf>
    void addToPlannerData(const Graph &graph, typename boost::graph_traits<Graph>::vertex_descriptor start,
                          typename boost::graph_traits<Graph>::vertex_descriptor goal, ompl::base::PlannerData &data,
                          StateOf stateOf, TagOf tagOf, LengthOf lengthOf)
    {
        for (const auto v : boost::make_iterator_range(vertices(graph)))
        {
            const ompl::base::PlannerDataVertex vertex(stateOf(v), tagOf(v));
            if (v == start)
                data.addStartVertex(vertex);
            else if (v == goal)
                data.addGoalVertex(vertex);
            else
                data.addVertex(vertex);
        }
        for (const auto e : boost::make_iterator_range(edges(graph)))
        {
            const auto u = static_cast<unsigned int>(source(e, graph));
            const auto v = static_cast<unsigned int>(target(e, graph));
            const ompl::base::Cost cost(lengthOf(e));
            data.addEdge(u, v, ompl::base::PlannerDataEdge(), cost);
            data.addEdge(v, u, ompl::base::PlannerDataEdge(), cost);
        }
    }
} // namespace ctopprm
