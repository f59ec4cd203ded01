#include "pipeline/PrefixTree.h"

#include "pipeline/StateDistance.h"

#include <algorithm>

namespace ctopprm
{
    std::size_t PrefixTree::find(std::size_t parent, const ompl::base::State *state, const StateEquality &equal) const
    {
        for (std::size_t n = parent == none ? firstRoot_ : nodes_[parent].firstChild; n != none;
             n = nodes_[n].nextSibling)
            if (equal(nodes_[n].state, state))
                return n;
        return none;
    }

    template <typename StateAt>
    std::size_t PrefixTree::insert(std::size_t count, StateAt &&stateAt, const ompl::base::SpaceInformation &si,
                                   std::size_t id, std::size_t &deepest, std::vector<std::size_t> *nodes)
    {
        const StateEquality equal(si);
        std::size_t at = none;
        std::size_t common = 0;
        while (common < count)
        {
            const std::size_t child = find(at, stateAt(common), equal);
            if (child == none)
                break;
            at = child;
            if (nodes)
                nodes->push_back(at);
            ++common;
        }
        deepest = at;
        for (std::size_t k = common; k < count; ++k)
        {
            nodes_.push_back({stateAt(k), id});
            const std::size_t added = nodes_.size() - 1;
            std::size_t &head = at == none ? firstRoot_ : nodes_[at].firstChild;
            nodes_[added].nextSibling = head;
            head = added;
            at = added;
            if (nodes)
                nodes->push_back(at);
        }
        return common;
    }

    std::optional<PrefixTree::Match> PrefixTree::add(const ompl::geometric::PathGeometric &path, std::size_t id)
    {
        std::size_t deepest = none;
        const std::size_t common = insert(
            path.getStateCount(), [&](std::size_t k) { return path.getState(static_cast<unsigned int>(k)); },
            *path.getSpaceInformation(), id, deepest, nullptr);
        if (common == 0)
            return std::nullopt;
        return Match{nodes_[deepest].path, common};
    }

    std::vector<std::size_t> PrefixTree::addSuffixes(const ompl::geometric::PathGeometric &path, std::size_t id)
    {
        const std::size_t n = path.getStateCount();
        std::vector<std::size_t> nodes;
        nodes.reserve(n);
        std::size_t deepest = none;
        insert(
            n, [&](std::size_t k) { return path.getState(static_cast<unsigned int>(n - 1 - k)); },
            *path.getSpaceInformation(), id, deepest, &nodes);
        std::reverse(nodes.begin(), nodes.end());
        return nodes;
    }
} // namespace ctopprm
