#include "pipeline/PathGraph.h"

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
                , onPath_(boost::num_vertices(graph.graph), false)
            {}

            std::vector<GraphPath> run(std::size_t start)
            {
                current_.vertices.push_back(start);
                onPath_[start] = true;
                expand(start, paths_.startState);
                return std::move(found_);
            }

        private:
            bool done() const { return found_.size() >= maxPaths_ || ptc_; }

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
                    if (onPath_[next])
                        continue;
                    const double length = extended(e, next, from);
                    if (length > maxLength_)
                        continue;
                    current_.vertices.push_back(next);
                    const double before = current_.length;
                    current_.length = length;
                    if (next == goal_)
                        found_.push_back(current_);
                    else
                    {
                        onPath_[next] = true;
                        expand(next, graph_[e].portal ? graph_[e].portal->get() : nullptr);
                        onPath_[next] = false;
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
            std::vector<bool> onPath_;
            GraphPath current_;
            std::vector<GraphPath> found_;
        };
    } // namespace

    std::vector<GraphPath> findSimplePaths(const PathGraph &graph, double maxLength, std::size_t maxPaths,
                                           const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto vertices = boost::num_vertices(graph.graph);
        if (graph.start >= vertices || graph.goal >= vertices)
            throw std::invalid_argument("findSimplePaths: start " + std::to_string(graph.start) + " or goal " +
                                        std::to_string(graph.goal) + " is not one of the graph's " +
                                        std::to_string(vertices) + " vertices");
        return Search(graph, maxLength, maxPaths, ptc).run(graph.start);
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
