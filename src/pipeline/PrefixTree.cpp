#include "pipeline/PrefixTree.h"

namespace ctopprm
{
    std::size_t PrefixTree::find(std::size_t parent, const ompl::base::State *state,
                                 const ompl::base::SpaceInformation &si) const
    {
        for (std::size_t n = parent == none ? firstRoot_ : nodes_[parent].firstChild; n != none;
             n = nodes_[n].nextSibling)
            if (si.equalStates(nodes_[n].state, state))
                return n;
        return none;
    }

    std::optional<PrefixTree::Match> PrefixTree::add(const ompl::geometric::PathGeometric &path, std::size_t id)
    {
        const auto &si = *path.getSpaceInformation();
        const std::size_t n = path.getStateCount();
        std::size_t at = none;
        std::size_t common = 0;
        while (common < n)
        {
            const std::size_t child = find(at, path.getState(static_cast<unsigned int>(common)), si);
            if (child == none)
                break;
            at = child;
            ++common;
        }
        std::optional<Match> match;
        if (common > 0)
            match = Match{nodes_[at].path, common};
        for (std::size_t s = common; s < n; ++s)
        {
            nodes_.push_back({path.getState(static_cast<unsigned int>(s)), id});
            const std::size_t added = nodes_.size() - 1;
            std::size_t &head = at == none ? firstRoot_ : nodes_[at].firstChild;
            nodes_[added].nextSibling = head;
            head = added;
            at = added;
        }
        return match;
    }
} // namespace ctopprm
