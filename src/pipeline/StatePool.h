#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <vector>

namespace ctopprm
{
    /// States of one space kept for reuse instead of freed. The shortening
    /// and the filtering make and drop thousands of short-lived states a
    /// solve, and an OMPL state is an allocation or two and as many frees
    /// (a poles solve took 11-14 % less time with a faster allocator,
    /// docs/benchmarks.md "Sessions 15 and 16"). The states are OMPL's own
    /// (SpaceInformation::allocState()), so a path may own one and free it
    /// as usual; the pool frees those it holds when it is destroyed.
    class StatePool
    {
    public:
        /// \p si may be null for a pool that is never asked for a state.
        explicit StatePool(ompl::base::SpaceInformationPtr si);
        ~StatePool();
        StatePool(const StatePool &) = delete;
        StatePool &operator=(const StatePool &) = delete;

        /// A state of unspecified value, owned by the caller.
        ompl::base::State *take();
        /// A copy of \p state, owned by the caller.
        ompl::base::State *copy(const ompl::base::State *state);
        /// Takes back \p state, a state of this pool's space that nothing else uses.
        void give(ompl::base::State *state);
        /// Takes back every state of \p path, leaving it empty; throws
        /// std::invalid_argument for a path of another space.
        void give(ompl::geometric::PathGeometric &path);

        /// Appends a copy of \p state to \p path (PathGeometric::append()).
        void append(ompl::geometric::PathGeometric &path, const ompl::base::State *state)
        {
            path.getStates().push_back(copy(state));
        }
        /// Makes \p path a copy of \p source (the path's assignment).
        void assign(ompl::geometric::PathGeometric &path, const ompl::geometric::PathGeometric &source);

    private:
        ompl::base::SpaceInformationPtr si_;
        std::vector<ompl::base::State *> free_;
    };

    /// A state of a pool for one scope: taken when made, given back when destroyed.
    class PooledState
    {
    public:
        explicit PooledState(StatePool &pool) : pool_(pool), state_(pool.take()) {}
        ~PooledState() { pool_.give(state_); }
        PooledState(const PooledState &) = delete;
        PooledState &operator=(const PooledState &) = delete;

        ompl::base::State *get() const { return state_; }

    private:
        StatePool &pool_;
        ompl::base::State *state_;
    };
} // namespace ctopprm
