#include "pipeline/PathGraph.h"

#include "pipeline/PeriodicCheck.h"
#include "pipeline/StateDistance.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

namespace ctopprm
{
    namespace
    {
        /// Best first: the partial path with the least length of a complete
        /// path through it (its length and remaining()) is extended next, so
        /// the paths come out shortest first and a search stopped at its cap
        /// keeps the shortest ones, not those of the first branches tried (a
        /// depth-first search capped at 500 paths on the poles kept few
        /// classes). That least length never falls as a partial path grows.
        ///
        /// The paths through one vertex twice continue from the partial
        /// paths the simple ones left, so no simple partial path is extended
        /// twice: searched again from the start, they made the first
        /// search's partial paths once more (poles2: 1,124 partial paths
        /// after the first search's 952, medians of 30 runs; its search 0.38
        /// -> 0.35 ms, the building's 0.36 -> 0.27; docs/benchmarks.md,
        /// "Session 29").
        class Search
        {
        public:
            /// \p revisits: the vertices a path may pass twice, 0 or 1.
            Search(const PathGraph &graph, double maxLength, int revisits,
                   const ompl::base::PlannerTerminationCondition &ptc)
                : graph_(graph.graph)
                , paths_(graph)
                , goal_(graph.goal)
                , maxLength_(maxLength)
                , revisits_(revisits)
                , stop_(ptc, 64)
                , distance_(graph.si ? std::make_optional<StateDistance>(*graph.si) : std::nullopt)
            {}

            /// Appends to \p found the simple paths from \p start, until
            /// \p found holds \p limit. Keeps, for passingOneVertexTwice(),
            /// the extensions that pass a vertex twice.
            void simplePaths(std::size_t start, std::size_t limit, std::vector<GraphPath> &found)
            {
                beam_ = beamPerPath * std::max<std::size_t>(limit, 1);
                const Node root{start, none, nullptr, 0.0, paths_.startState, 0};
                push(root, remaining(root));
                search(0, limit, found);
            }

            /// Appends to \p found the paths that pass one vertex twice, until
            /// \p found holds \p limit, from the extensions simplePaths() kept:
            /// it extended every simple partial path within the bound unless
            /// \p found is full, ptc fired, or the beam dropped it.
            void passingOneVertexTwice(std::size_t limit, std::vector<GraphPath> &found)
            {
                open_.clear();
                if (found.size() >= limit)
                    return;
                for (const auto &[atLeast, node] : passingTwice_)
                {
                    nodes_.push_back(node);
                    open_.emplace_back(atLeast, nodes_.size() - 1);
                }
                passingTwice_.clear();
                std::make_heap(open_.begin(), open_.end(), later);
                trim();
                search(1, limit, found);
            }

        private:
            static constexpr std::size_t none = static_cast<std::size_t>(-1);

            /// A partial path: its last vertex and the partial path it extends.
            struct Node
            {
                std::size_t vertex;
                std::size_t parent;        ///< none at the start
                const PathGraphEdge *edge; ///< from the parent's vertex
                double length;
                const ompl::base::State *from; ///< the last portal (with portals)
                int revisits;                  ///< vertices on it twice
            };
            /// (least length of a start-goal path through it, node index):
            /// ties go to the node made first, so the search repeats.
            using Entry = std::pair<double, std::size_t>;

            static bool later(const Entry &a, const Entry &b) { return a > b; }

            /// Extends the partial paths of open_ that pass \p revisitsAllowed
            /// vertices twice, best first, until \p found holds \p limit.
            void search(int revisitsAllowed, std::size_t limit, std::vector<GraphPath> &found)
            {
                while (!open_.empty() && found.size() < limit && !stop_.fired())
                {
                    std::pop_heap(open_.begin(), open_.end(), later);
                    const std::size_t at = open_.back().second;
                    open_.pop_back();
                    if (nodes_[at].vertex != goal_)
                    {
                        expand(at, revisitsAllowed);
                        trim();
                    }
                    else
                        found.push_back(path(at));
                }
            }

            /// Partial paths kept per path wanted. In a large cluster graph with
            /// a loose bound the partial paths shorter than the paths wanted
            /// are exponentially many; beyond twice this many the longest are
            /// dropped, a beam search from there on. The building with 60
            /// clusters and kappa_p 3: 160 ms of search with 16 a path, 50 ms
            /// with 4, 24 ms with 2 (the depth-first search: 8 ms); the shipped
            /// scenes give the same paths with 4 as with 16, fewer with 2.
            static constexpr std::size_t beamPerPath = 4;

            void trim()
            {
                if (open_.size() <= 2 * beam_)
                    return;
                std::nth_element(open_.begin(), open_.begin() + static_cast<std::ptrdiff_t>(beam_), open_.end());
                open_.erase(open_.begin() + static_cast<std::ptrdiff_t>(beam_), open_.end());
                std::make_heap(open_.begin(), open_.end(), later);
            }

            /// What any path through \p node adds to its length at least:
            /// the straight distance from its last portal to the goal, where
            /// the graph has portals (A*'s estimate: it never overestimates,
            /// and it falls along an edge by no more than the edge adds, so
            /// the paths still come out shortest first). Partial paths that
            /// head away from the goal are extended later or, past the bound,
            /// never, and no longer crowd the beam: the poles' search took
            /// 0.66 ms instead of 0.96, poles1's 0.12 instead of 0.73 (medians
            /// of 100 runs); 16 of 600 poles and building runs returned other
            /// paths, 8 with a class more, one with one fewer
            /// (docs/benchmarks.md, "Session 13").
            double remaining(const Node &node) const
            {
                // As extended(): without the space information the lengths are the edges'.
                if (node.vertex == goal_ || node.from == nullptr || !distance_ || paths_.goalState == nullptr)
                    return 0.0;
                return (*distance_)(node.from, paths_.goalState);
            }

            void push(const Node &node, double atLeast)
            {
                nodes_.push_back(node);
                open_.emplace_back(atLeast, nodes_.size() - 1);
                std::push_heap(open_.begin(), open_.end(), later);
            }

            GraphPath path(std::size_t at) const
            {
                // Counted first, then filled from its end: the search finds
                // hundreds of paths a solve, and a list grown vertex by vertex
                // is reallocated several times each.
                std::size_t count = 0;
                for (std::size_t n = at; n != none; n = nodes_[n].parent)
                    ++count;
                GraphPath result{std::vector<std::size_t>(count), nodes_[at].length};
                for (std::size_t n = at; n != none; n = nodes_[n].parent)
                    result.vertices[--count] = nodes_[n].vertex;
                return result;
            }

            /// The length of \p node continued along \p e to \p next.
            double extended(const Node &node, const PathGraph::Graph::edge_descriptor &e, std::size_t next) const
            {
                const auto &edge = graph_[e];
                if (!edge.portal || !distance_ || node.from == nullptr)
                    return node.length + edge.length;
                const auto *portal = edge.portal->get();
                double length = node.length + (*distance_)(node.from, portal);
                if (next == goal_)
                    length += (*distance_)(portal, paths_.goalState);
                return length;
            }

            void expand(std::size_t at, int revisitsAllowed)
            {
                const Node node = nodes_[at];
                // The partial path's vertices and edges, gathered once for
                // all its out-edges. The start is listed twice, so it is
                // never revisited; the goal ends a path.
                onPath_.clear();
                usedEdges_.clear();
                for (std::size_t n = at; n != none; n = nodes_[n].parent)
                {
                    onPath_.push_back(nodes_[n].vertex);
                    usedEdges_.push_back(nodes_[n].edge);
                }
                onPath_.push_back(onPath_.back());
                for (const auto e : boost::make_iterator_range(boost::out_edges(node.vertex, graph_)))
                {
                    const std::size_t next = boost::target(e, graph_);
                    const PathGraphEdge *edge = &graph_[e];
                    const auto visits = std::count(onPath_.begin(), onPath_.end(), next);
                    const bool revisit = visits > 0;
                    // An edge on the path has both its vertices on it.
                    if (visits >= 2 || (revisit && node.revisits >= revisits_) ||
                        (revisit && std::find(usedEdges_.begin(), usedEdges_.end(), edge) != usedEdges_.end()))
                        continue;
                    const Node extension{next,
                                         at,
                                         edge,
                                         extended(node, e, next),
                                         edge->portal ? edge->portal->get() : nullptr,
                                         node.revisits + (revisit ? 1 : 0)};
                    const double atLeast = extension.length + remaining(extension);
                    if (atLeast > maxLength_)
                        continue;
                    if (extension.revisits > revisitsAllowed)
                        passingTwice_.emplace_back(atLeast, extension);
                    else
                        push(extension, atLeast);
                }
            }

            const PathGraph::Graph &graph_;
            const PathGraph &paths_;
            std::size_t goal_;
            double maxLength_;
            int revisits_;
            PeriodicCheck stop_;
            const std::optional<StateDistance> distance_; ///< of the graph's space, when it has one
            std::vector<Node> nodes_;                     ///< every partial path made, each once
            std::vector<Entry> open_;                     ///< a heap of the partial paths not yet extended
            std::vector<std::pair<double, Node>>
                passingTwice_;                ///< (as Entry) the first search's extensions through a vertex twice
            std::vector<std::size_t> onPath_; ///< expand()'s buffers
            std::vector<const PathGraphEdge *> usedEdges_; ///< (the root's edge is null)
            std::size_t beam_{0};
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
        Search search(graph, maxLength, revisits == Revisits::one ? 1 : 0, ptc);
        std::vector<GraphPath> found;
        search.simplePaths(graph.start, maxPaths, found);
        if (revisits == Revisits::one)
            search.passingOneVertexTwice(maxPaths, found);
        return found;
    }

    namespace
    {
        /// The states of \p graphPath's edges' paths joined end to end, into \p states.
        void joinEdgePaths(const PathGraph &graph, const GraphPath &graphPath,
                           std::vector<const ompl::base::State *> &states)
        {
            const auto &g = graph.graph;
            states.clear();
            for (std::size_t i = 0; i + 1 < graphPath.vertices.size(); ++i)
            {
                const std::size_t a = graphPath.vertices[i];
                const std::size_t b = graphPath.vertices[i + 1];
                // An edge's path runs from its lower vertex: read backwards when walked the other way.
                const auto &piece = *g[boost::edge(a, b, g).first].path;
                const unsigned int count = piece.getStateCount();
                // The pieces meet at a vertex: keep one copy of it.
                for (unsigned int s = states.empty() ? 0 : 1; s < count; ++s)
                    states.push_back(piece.getState(a > b ? count - 1 - s : s));
            }
        }
    } // namespace

    RawPaths assemblePaths(const ompl::base::SpaceInformationPtr &si, const PathGraph &graph,
                           const std::vector<GraphPath> &graphPaths)
    {
        std::vector<std::shared_ptr<const ompl::geometric::PathGeometric>> holders;
        holders.reserve(boost::num_edges(graph.graph));
        for (const auto e : boost::make_iterator_range(boost::edges(graph.graph)))
            holders.push_back(graph.graph[e].path);
        RawPaths result(std::move(holders), graphPaths.size());
        std::vector<const ompl::base::State *> states;
        for (const auto &p : graphPaths)
        {
            joinEdgePaths(graph, p, states);
            result.addView(si, states);
        }
        return result;
    }
} // namespace ctopprm
