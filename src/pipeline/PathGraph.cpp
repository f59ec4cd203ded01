#include "pipeline/PathGraph.h"

#include "pipeline/PeriodicCheck.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ctopprm
{
    namespace
    {
        /// Best first: the partial path of least length is extended next, so
        /// the paths come out shortest first and a search stopped at its cap
        /// keeps the shortest ones, not those of the first branches tried (a
        /// depth-first search capped at 500 paths on the poles kept few
        /// classes). A partial path's length never falls as it grows.
        class Search
        {
        public:
            Search(const PathGraph &graph, double maxLength, const ompl::base::PlannerTerminationCondition &ptc)
                : graph_(graph.graph), paths_(graph), goal_(graph.goal), maxLength_(maxLength), stop_(ptc, 64)
            {}

            /// Appends to \p found the paths from \p start that pass exactly
            /// \p revisits vertices twice, until \p found holds \p limit.
            void run(std::size_t start, int revisits, std::size_t limit, std::vector<GraphPath> &found)
            {
                open_.clear();
                push(Partial{{start}, {}, 0.0, paths_.startState, 0});
                while (!open_.empty() && found.size() < limit && !stop_.fired())
                {
                    std::pop_heap(open_.begin(), open_.end(), later);
                    Partial partial = std::move(open_.back().second);
                    open_.pop_back();
                    if (partial.vertices.back() == goal_)
                    {
                        if (partial.revisits == revisits)
                            found.push_back(GraphPath{std::move(partial.vertices), partial.length});
                        continue;
                    }
                    expand(partial, revisits);
                }
            }

        private:
            struct Partial
            {
                std::vector<std::size_t> vertices;
                std::vector<const PathGraphEdge *> edges;
                double length;
                const ompl::base::State *from; ///< the last portal (with portals)
                int revisits;                  ///< vertices on it twice
            };
            /// (length, order pushed): ties go to the earlier, so the search repeats.
            using Entry = std::pair<std::pair<double, std::size_t>, Partial>;

            static bool later(const Entry &a, const Entry &b) { return a.first > b.first; }

            void push(Partial partial)
            {
                open_.emplace_back(std::make_pair(partial.length, pushed_++), std::move(partial));
                std::push_heap(open_.begin(), open_.end(), later);
            }

            /// The length of \p partial continued along \p e to \p next.
            double extended(const Partial &partial, const PathGraph::Graph::edge_descriptor &e, std::size_t next) const
            {
                const auto &edge = graph_[e];
                if (!edge.portal || paths_.si == nullptr || partial.from == nullptr)
                    return partial.length + edge.length;
                const auto *portal = edge.portal->get();
                double length = partial.length + paths_.si->distance(partial.from, portal);
                if (next == goal_)
                    length += paths_.si->distance(portal, paths_.goalState);
                return length;
            }

            void expand(const Partial &partial, int revisitsAllowed)
            {
                const std::size_t at = partial.vertices.back();
                for (const auto e : boost::make_iterator_range(boost::out_edges(at, graph_)))
                {
                    const std::size_t next = boost::target(e, graph_);
                    const PathGraphEdge *edge = &graph_[e];
                    // The start is never revisited; the goal ends a branch.
                    const auto visits = std::count(partial.vertices.begin(), partial.vertices.end(), next);
                    const bool revisit = visits > 0;
                    if (next == partial.vertices.front() || visits >= 2 ||
                        (revisit && partial.revisits >= revisitsAllowed) ||
                        std::find(partial.edges.begin(), partial.edges.end(), edge) != partial.edges.end())
                        continue;
                    const double length = extended(partial, e, next);
                    if (length > maxLength_)
                        continue;
                    Partial longer{partial.vertices, partial.edges, length,
                                   edge->portal ? edge->portal->get() : nullptr, partial.revisits + (revisit ? 1 : 0)};
                    longer.vertices.push_back(next);
                    longer.edges.push_back(edge);
                    push(std::move(longer));
                }
            }

            const PathGraph::Graph &graph_;
            const PathGraph &paths_;
            std::size_t goal_;
            double maxLength_;
            PeriodicCheck stop_;
            std::vector<Entry> open_;
            std::size_t pushed_{0};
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
        Search search(graph, maxLength, ptc);
        std::vector<GraphPath> found;
        search.run(graph.start, 0, maxPaths, found);
        if (revisits == Revisits::one)
            search.run(graph.start, 1, std::min(maxPaths, 2 * found.size()), found);
        return found;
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
