#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace ctopprm
{
    class StateEquality;

    /// A trie of paths by their states: the raw paths of one cluster graph
    /// are its edges' paths joined end to end, so most share long prefixes
    /// with an earlier one (on the poles 92-97 % of the forward pull's motion
    /// checks repeated one made for an earlier raw path). A pass along a path
    /// whose steps read only the states before them can replay, on the
    /// common prefix, what it did on the earlier path.
    ///
    /// States are told apart by si->equalStates(); the paths added must
    /// outlive the tree.
    class PrefixTree
    {
    public:
        /// An earlier path and how many leading states it has in common with the one added.
        struct Match
        {
            std::size_t path;
            std::size_t states;
        };

        /// Adds \p path as number \p id; returns the earlier path with which
        /// it shares the longest prefix (the first added, on a tie), nothing
        /// when none starts at its first state.
        std::optional<Match> add(const ompl::geometric::PathGeometric &path, std::size_t id);

        /// Adds \p path walked from its last state to its first (a tree of
        /// suffixes, kept apart from one of prefixes); returns the node of
        /// each state: the node of state i stands for states i..n-1, the same
        /// node on every path added that ends with those states.
        std::vector<std::size_t> addSuffixes(const ompl::geometric::PathGeometric &path, std::size_t id);

    private:
        static constexpr std::size_t none = static_cast<std::size_t>(-1);

        struct Node
        {
            const ompl::base::State *state;
            std::size_t path; ///< the first path through it
            std::size_t firstChild{none};
            std::size_t nextSibling{none};
        };

        /// Walks \p count states, the k-th being \p stateAt(k), down from the
        /// roots, adding the nodes missing for path \p id; returns how many
        /// states were there already, and the node of each state in \p nodes
        /// when given.
        template <typename StateAt>
        std::size_t insert(std::size_t count, StateAt &&stateAt, const ompl::base::SpaceInformation &si, std::size_t id,
                           std::size_t &deepest, std::vector<std::size_t> *nodes);

        /// The child of \p parent (a root when none) holding \p state, or none.
        std::size_t find(std::size_t parent, const ompl::base::State *state, const StateEquality &equal) const;

        std::vector<Node> nodes_;
        std::size_t firstRoot_{none};
    };
} // namespace ctopprm
