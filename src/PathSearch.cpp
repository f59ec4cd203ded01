#include "PathSearch.h"

namespace ctopprm
{
    namespace
    {
        class Search
        {
        public:
            Search(const ClusterGraph &graph, std::size_t goal, double maxLength, std::size_t maxPaths,
                   const ompl::base::PlannerTerminationCondition &ptc)
                : graph_(graph)
                , goal_(goal)
                , maxLength_(maxLength)
                , maxPaths_(maxPaths)
                , ptc_(ptc)
                , onPath_(boost::num_vertices(graph), false)
            {}

            std::vector<ClusterPath> run(std::size_t start)
            {
                current_.clusters.push_back(start);
                onPath_[start] = true;
                expand(start);
                return std::move(found_);
            }

        private:
            bool done() const { return found_.size() >= maxPaths_ || ptc_; }

            void expand(std::size_t at)
            {
                for (const auto e : boost::make_iterator_range(boost::out_edges(at, graph_)))
                {
                    if (done())
                        return;
                    const std::size_t next = boost::target(e, graph_);
                    const double length = current_.length + graph_[e].length;
                    if (onPath_[next] || length > maxLength_)
                        continue;
                    current_.clusters.push_back(next);
                    const double before = current_.length;
                    current_.length = length;
                    if (next == goal_)
                        found_.push_back(current_);
                    else
                    {
                        onPath_[next] = true;
                        expand(next);
                        onPath_[next] = false;
                    }
                    current_.length = before;
                    current_.clusters.pop_back();
                }
            }

            const ClusterGraph &graph_;
            std::size_t goal_;
            double maxLength_;
            std::size_t maxPaths_;
            const ompl::base::PlannerTerminationCondition &ptc_;
            std::vector<bool> onPath_;
            ClusterPath current_;
            std::vector<ClusterPath> found_;
        };
    } // namespace

    std::vector<ClusterPath> findClusterPaths(const ClusterGraph &graph, std::size_t start, std::size_t goal,
                                              double maxLength, std::size_t maxPaths,
                                              const ompl::base::PlannerTerminationCondition &ptc)
    {
        return Search(graph, goal, maxLength, maxPaths, ptc).run(start);
    }

    ompl::geometric::PathGeometric assemblePath(const ompl::base::SpaceInformationPtr &si, const ClusterGraph &graph,
                                                const ClusterPath &clusterPath)
    {
        ompl::geometric::PathGeometric result(si);
        for (std::size_t i = 0; i + 1 < clusterPath.clusters.size(); ++i)
        {
            const std::size_t a = clusterPath.clusters[i];
            const std::size_t b = clusterPath.clusters[i + 1];
            auto piece = *graph[boost::edge(a, b, graph).first].path;
            if (a > b)
                piece.reverse();
            // The pieces meet at a centroid: keep one copy of it.
            for (unsigned int s = result.getStateCount() == 0 ? 0 : 1; s < piece.getStateCount(); ++s)
                result.append(piece.getState(s));
        }
        return result;
    }
} // namespace ctopprm
