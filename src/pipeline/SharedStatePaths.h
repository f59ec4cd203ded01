#pragma once

#include "pipeline/StatePool.h"

#include <ompl/geometric/PathGeometric.h>

#include <vector>

namespace ctopprm
{
    /// Paths that share their states, read-only: each state is one of the
    /// paths they were made from (which must outlive them) or one made for
    /// them and held here. The first filtering round pulls hundreds of raw
    /// paths at once, and three in four of the states a pull writes are
    /// those of an earlier pull's result on a common prefix or suffix; as
    /// copies, they were most of the round's allocations (docs/benchmarks.md,
    /// "Session 22"). A path copied out of paths() owns its copy.
    class SharedStatePaths
    {
    public:
        /// The states made here are taken from \p pool and given back to it.
        explicit SharedStatePaths(StatePool &pool) : pool_(pool) {}
        ~SharedStatePaths();
        SharedStatePaths(const SharedStatePaths &) = delete;
        SharedStatePaths &operator=(const SharedStatePaths &) = delete;

        /// The paths, to be filled (never by a copy: a copy owns its states)
        /// within the room reserved: growing, the vector would copy them.
        std::vector<ompl::geometric::PathGeometric> &paths() { return paths_; }
        const std::vector<ompl::geometric::PathGeometric> &paths() const { return paths_; }

        /// A copy of \p state that the paths may share, held until this
        /// object is destroyed.
        ompl::base::State *hold(const ompl::base::State *state);

        /// Appends a path through \p path's states (shared: \p path must
        /// outlive this object); std::invalid_argument beyond the room
        /// reserved in paths().
        void addView(const ompl::geometric::PathGeometric &path);

    private:
        StatePool &pool_;
        std::vector<ompl::geometric::PathGeometric> paths_;
        std::vector<ompl::base::State *> held_;
    };

    /// Makes \p view, an empty path, a path through \p path's states, not
    /// copied: \p view must be emptied before it is destroyed, and \p path
    /// must outlive it.
    void viewStates(ompl::geometric::PathGeometric &view, const ompl::geometric::PathGeometric &path);
} // namespace ctopprm
