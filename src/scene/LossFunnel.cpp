#include <ctopprm/scene/LossFunnel.h>

#include <ctopprm/scene/GateLabeller.h>

#include <algorithm>
#include <deque>
#include <map>
#include <sstream>

namespace ctopprm::scene
{
    namespace
    {
        Loss lossAt(PathStage stage)
        {
            switch (stage)
            {
            case PathStage::raw:
                return Loss::search;
            case PathStage::shortened:
                return Loss::shortening;
            case PathStage::pruned:
                return Loss::prune;
            case PathStage::distinct:
                return Loss::uvdFilter;
            }
            return Loss::none;
        }

        std::vector<std::string> words(const std::string &text)
        {
            std::istringstream in(text);
            std::vector<std::string> list;
            for (std::string w; in >> w;)
                list.push_back(w);
            return list;
        }
    } // namespace

    const char *lossName(Loss loss)
    {
        switch (loss)
        {
        case Loss::roadmap:
            return "roadmap";
        case Loss::search:
            return "search";
        case Loss::shortening:
            return "shortening";
        case Loss::prune:
            return "prune";
        case Loss::uvdFilter:
            return "uvd filter";
        case Loss::none:
            break;
        }
        return "found";
    }

    bool roadmapHasLabel(const ompl::base::PlannerData &roadmap, const RobotPosition &position,
                         const std::vector<Gate> &gates, const std::vector<std::string> &label)
    {
        if (roadmap.numStartVertices() == 0 || roadmap.numGoalVertices() == 0)
            return false;
        const unsigned int start = roadmap.getStartIndex(0);
        const unsigned int goal = roadmap.getGoalIndex(0);
        const std::size_t k = label.size();
        // A walk's label is its edges' labels joined, a gate repeated across a
        // joint listed once (as gateLabel() does): search (vertex, gates matched).
        std::map<std::pair<unsigned int, unsigned int>, std::vector<std::string>> edgeLabels;
        // Each edge's label from its lower vertex index to its higher.
        auto edgeLabel = [&](unsigned int u, unsigned int v) -> const std::vector<std::string> & {
            const auto key = std::minmax(u, v);
            auto found = edgeLabels.find(key);
            if (found == edgeLabels.end())
            {
                const std::vector<Eigen::Vector3d> segment{position(roadmap.getVertex(key.first).getState()),
                                                           position(roadmap.getVertex(key.second).getState())};
                found = edgeLabels.emplace(key, gateLabel(segment, gates)).first;
            }
            return found->second;
        };
        std::vector<std::vector<bool>> seen(roadmap.numVertices(), std::vector<bool>(k + 1, false));
        std::deque<std::pair<unsigned int, std::size_t>> open{{start, 0}};
        seen[start][0] = true;
        std::vector<unsigned int> out;
        while (!open.empty())
        {
            const auto [v, matched] = open.front();
            open.pop_front();
            if (v == goal && matched == k)
                return true;
            roadmap.getEdges(v, out);
            for (unsigned int w : out)
            {
                auto gatesOnEdge = edgeLabel(v, w);
                if (v > w)
                    std::reverse(gatesOnEdge.begin(), gatesOnEdge.end());
                std::size_t at = 0;
                if (!gatesOnEdge.empty() && matched > 0 && gatesOnEdge.front() == label[matched - 1])
                    at = 1;
                std::size_t next = matched;
                bool fits = true;
                for (; at < gatesOnEdge.size() && fits; ++at, ++next)
                    fits = next < k && gatesOnEdge[at] == label[next];
                if (fits && !seen[w][next])
                {
                    seen[w][next] = true;
                    open.emplace_back(w, next);
                }
            }
        }
        return false;
    }

    LossFunnel::LossFunnel(const Scene &scene) : scene_(scene) {}

    PathsObserver LossFunnel::observer()
    {
        stages_.clear();
        return [this](PathStage stage, unsigned int, const std::vector<ompl::geometric::PathGeometric> &paths) {
            std::set<std::string> labels;
            for (const auto &p : paths)
                labels.insert(labelText(gateLabel(p, scene_.robotPosition(), scene_.gates)));
            stages_.emplace_back(stage, std::move(labels));
        };
    }

    std::vector<Loss> LossFunnel::losses(const ompl::base::PlannerData &roadmap) const
    {
        std::vector<Loss> result;
        for (const auto &cls : scene_.classes)
        {
            Loss loss = Loss::none;
            if (!roadmapHasLabel(roadmap, scene_.robotPosition(), scene_.gates, words(cls)))
                loss = Loss::roadmap;
            else
            {
                // A raw path that passes a cluster twice may first be
                // labelled otherwise and gain the class when shortened: the
                // class is lost where it leaves the candidates for good.
                std::size_t after = 0;
                for (std::size_t i = 0; i < stages_.size(); ++i)
                    if (stages_[i].second.count(cls) != 0)
                        after = i + 1;
                if (stages_.empty())
                    loss = Loss::search;
                else if (after < stages_.size())
                    loss = lossAt(stages_[after].first);
            }
            result.push_back(loss);
        }
        return result;
    }
} // namespace ctopprm::scene
