#include "comparison/VisibilityGraph.h"

#include "pipeline/CheckCounts.h"

#include <ctopprm/PlannerDataProperties.h>

#include "pipeline/PlannerDataExport.h"

#include <boost/graph/connected_components.hpp>

namespace ctopprm
{
    VisibilityGraph::VisibilityGraph(ompl::base::SpaceInformationPtr si, const ompl::base::State *start,
                                     const ompl::base::State *goal)
        : si_(std::move(si))
    {
        start_ = addGuard(start);
        goal_ = addGuard(goal);
    }

    VisibilityGraph::~VisibilityGraph()
    {
        for (auto v : boost::make_iterator_range(boost::vertices(graph_)))
            si_->freeState(graph_[v].state);
    }

    VisibilityGraph::Vertex VisibilityGraph::addGuard(const ompl::base::State *state)
    {
        return boost::add_vertex(VertexData{si_->cloneState(state), true}, graph_);
    }

    VisibilityGraph::Vertex VisibilityGraph::addConnector(const ompl::base::State *state,
                                                          const std::vector<Vertex> &guards)
    {
        const Vertex c = boost::add_vertex(VertexData{si_->cloneState(state), false}, graph_);
        for (Vertex g : guards)
            boost::add_edge(c, g, graph_);
        return c;
    }

    void VisibilityGraph::moveConnector(Vertex connector, const ompl::base::State *state)
    {
        si_->copyState(graph_[connector].state, state);
    }

    std::vector<VisibilityGraph::Vertex> VisibilityGraph::visibleGuards(const ompl::base::State *state,
                                                                        std::size_t limit) const
    {
        std::vector<Vertex> seen;
        for (auto v : boost::make_iterator_range(boost::vertices(graph_)))
            if (graph_[v].guard && countedCheckMotion(*si_, state, graph_[v].state))
            {
                seen.push_back(v);
                if (seen.size() >= limit)
                    break;
            }
        return seen;
    }

    std::vector<VisibilityGraph::Vertex> VisibilityGraph::commonConnectors(Vertex a, Vertex b) const
    {
        std::vector<Vertex> common;
        for (auto n : boost::make_iterator_range(boost::adjacent_vertices(a, graph_)))
            if (!graph_[n].guard && boost::edge(n, b, graph_).second)
                common.push_back(n);
        return common;
    }

    ompl::geometric::PathGeometric VisibilityGraph::detour(Vertex a, const ompl::base::State *via, Vertex b) const
    {
        ompl::geometric::PathGeometric path(si_, graph_[a].state, via);
        path.append(graph_[b].state);
        return path;
    }

    bool VisibilityGraph::connectsQuery() const
    {
        std::vector<int> component(boost::num_vertices(graph_));
        boost::connected_components(graph_, component.data());
        return component[start_] == component[goal_];
    }

    std::size_t VisibilityGraph::guardCount() const
    {
        std::size_t count = 0;
        for (auto v : boost::make_iterator_range(boost::vertices(graph_)))
            count += graph_[v].guard ? 1 : 0;
        return count;
    }

    PathGraph VisibilityGraph::toPathGraph() const
    {
        PathGraph result;
        result.start = start_;
        result.goal = goal_;
        auto &g = result.graph;
        g = PathGraph::Graph(boost::num_vertices(graph_));
        for (auto e : boost::make_iterator_range(boost::edges(graph_)))
        {
            auto u = boost::source(e, graph_);
            auto v = boost::target(e, graph_);
            if (u > v)
                std::swap(u, v);
            auto path = std::make_shared<const ompl::geometric::PathGeometric>(si_, graph_[u].state, graph_[v].state);
            const double length = path->length();
            boost::add_edge(u, v, PathGraphEdge{std::move(path), length, nullptr}, g);
        }
        return result;
    }

    void VisibilityGraph::addTo(ompl::base::PlannerData &data) const
    {
        data.properties[property::vertexTag] = property::vertexTagGuard;
        addToPlannerData(
            graph_, start_, goal_, data, [this](Vertex v) { return graph_[v].state; },
            [this](Vertex v) { return graph_[v].guard ? 1 : 0; },
            [this](Graph::edge_descriptor e) {
                return si_->distance(graph_[boost::source(e, graph_)].state, graph_[boost::target(e, graph_)].state);
            });
    }
} // namespace ctopprm
