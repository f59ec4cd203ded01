#include "pipeline/PathGraph.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ctopprm
{
    namespace
    {
        class Search
        {
        public:
            Search(const PathGraph &graph, double maxLength, std::size_t maxPaths,
                   const ompl::base::PlannerTerminationCondition &ptc)
                : graph_(graph.graph)
                , paths_(graph)
                , goal_(graph.goal)
                , maxLength_(maxLength)
                , maxPaths_(maxPaths)
                , ptc_(ptc)
                , visits_(boost::num_vertices(graph.graph), 0)
            {}

            std::vector<GraphPath> run(std::size_t start, Revisits revisits)
            {
                current_.vertices.push_back(start);
                visits_[start] = 2;
                limit_ = maxPaths_;
                expand(start, paths_.startState);
                if (revisits == Revisits::one)
                {
                    revisitsAllowed_ = 1;
                    limit_ = std::min(maxPaths_, 2 * found_.size());
                    expand(start, paths_.startState);
                }
                return std::move(found_);
            }

        private:
            bool done() const { return found_.size() >= limit_ || ptc_; }

            /// The length of the path so far continued along \p e to \p next,
            /// the last point measured from being \p from (with portals).
            double extended(const PathGraph::Graph::edge_descriptor &e, std::size_t next,
                            const ompl::base::State *from) const
            {
                const auto &edge = graph_[e];
                if (!edge.portal || paths_.si == nullptr || from == nullptr)
                    return current_.length + edge.length;
                const auto *portal = edge.portal->get();
                double length = current_.length + paths_.si->distance(from, portal);
                if (next == goal_)
                    length += paths_.si->distance(portal, paths_.goalState);
                return length;
            }

            void expand(std::size_t at, const ompl::base::State *from)
            {
                for (const auto e : boost::make_iterator_range(boost::out_edges(at, graph_)))
                {
                    if (done())
                        return;
                    const std::size_t next = boost::target(e, graph_);
                    const PathGraphEdge *edge = &graph_[e];
                    // The start is never revisited; the goal ends a branch.
                    const bool revisit = visits_[next] > 0;
                    if (visits_[next] >= 2 || (revisit && revisits_ >= revisitsAllowed_) ||
                        std::find(usedEdges_.begin(), usedEdges_.end(), edge) != usedEdges_.end())
                        continue;
                    const double length = extended(e, next, from);
                    if (length > maxLength_)
                        continue;
                    current_.vertices.push_back(next);
                    const double before = current_.length;
                    current_.length = length;
                    if (next == goal_)
                    {
                        if (revisits_ == revisitsAllowed_)
                            found_.push_back(current_);
                    }
                    else
                    {
                        ++visits_[next];
                        revisits_ += revisit;
                        usedEdges_.push_back(edge);
                        expand(next, graph_[e].portal ? graph_[e].portal->get() : nullptr);
                        usedEdges_.pop_back();
                        revisits_ -= revisit;
                        --visits_[next];
                    }
                    current_.length = before;
                    current_.vertices.pop_back();
                }
            }

            const PathGraph::Graph &graph_;
            const PathGraph &paths_;
            std::size_t goal_;
            double maxLength_;
            std::size_t maxPaths_;
            const ompl::base::PlannerTerminationCondition &ptc_;
            std::vector<int> visits_;
            int revisits_{0};        ///< vertices on the current path twice
            int revisitsAllowed_{0}; ///< in this round: 0, then 1; a path is kept with exactly this many
            std::size_t limit_{0};
            std::vector<const PathGraphEdge *> usedEdges_;
            GraphPath current_;
            std::vector<GraphPath> found_;
        };
    } // namespace

    std::vector<GraphPath> findGraphPaths(const PathGraph &graph, double maxLength, std::size_t maxPaths,
                                          Revisits revisits, const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto vertices = boost::num_vertices(graph.graph);
        if (graph.start >= vertices || graph.goal >= vertices)
            throw std::invalid_argument("findGraphPaths: start " + std::to_string(graph.start) + " or goal " +
                                        std::to_string(graph.goal) + " is not one of the graph's " +
                                        std::to_string(vertices) + " vertices");
        return Search(graph, maxLength, maxPaths, ptc).run(graph.start, revisits);
    }

    ompl::geometric::PathGeometric assemblePath(const ompl::base::SpaceInformationPtr &si, const PathGraph &graph,
                                                const GraphPath &graphPath)
    {
        ompl::geometric::PathGeometric result(si);
        const auto &g = graph.graph;
        for (std::size_t i = 0; i + 1 < graphPath.vertices.size(); ++i)
        {
            const std::size_t a = graphPath.vertices[i];
            const std::size_t b = graphPath.vertices[i + 1];
            auto piece = *g[boost::edge(a, b, g).first].path;
            if (a > b)
                piece.reverse();
            // The pieces meet at a vertex: keep one copy of it.
            for (unsigned int s = result.getStateCount() == 0 ? 0 : 1; s < piece.getStateCount(); ++s)
                result.append(piece.getState(s));
        }
        return result;
    }
} // namespace ctopprm
