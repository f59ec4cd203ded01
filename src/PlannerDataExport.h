#pragma once

#include <ompl/base/PlannerData.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/range/iterator_range.hpp>

namespace ctopprm
{
    /// Adds an undirected Boost graph whose vertex 0 is the start and vertex 1
    /// the goal to \p data, keeping vertex indices: each vertex with the
    /// state \p stateOf(v) and tag \p tagOf(v), each edge both ways with cost
    /// \p lengthOf(e).
    template <typename Graph, typename StateOf, typename TagOf, typename LengthOf>
    void addToPlannerData(const Graph &graph, ompl::base::PlannerData &data, StateOf stateOf, TagOf tagOf,
                          LengthOf lengthOf)
    {
        for (const auto v : boost::make_iterator_range(boost::vertices(graph)))
        {
            const ompl::base::PlannerDataVertex vertex(stateOf(v), tagOf(v));
            if (v == 0)
                data.addStartVertex(vertex);
            else if (v == 1)
                data.addGoalVertex(vertex);
            else
                data.addVertex(vertex);
        }
        for (const auto e : boost::make_iterator_range(boost::edges(graph)))
        {
            const auto u = static_cast<unsigned int>(boost::source(e, graph));
            const auto v = static_cast<unsigned int>(boost::target(e, graph));
            const ompl::base::Cost cost(lengthOf(e));
            data.addEdge(u, v, ompl::base::PlannerDataEdge(), cost);
            data.addEdge(v, u, ompl::base::PlannerDataEdge(), cost);
        }
    }
} // namespace ctopprm
