#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <memory>
#include <vector>

namespace ctopprm
{
    /**
     * \brief The candidate paths a MultiPathPlanner finds before filtering,
     * read-only.
     *
     * Either every path owns its states, or every path views states that
     * another object holds (a path graph's edge paths, kept alive here): a
     * raw path of a graph is its edges' paths joined end to end, and reading
     * their states instead of copying them saved 4 % of a poles solve's
     * instructions (docs/benchmarks.md, "Session 18"). A path copied out of
     * paths() owns its copy.
     */
    class RawPaths
    {
    public:
        RawPaths() = default;
        /// Paths that own their states.
        explicit RawPaths(std::vector<ompl::geometric::PathGeometric> owned);
        /// Room for \p count views (addView()) of the states of \p holders'
        /// paths, kept alive as long as this object.
        RawPaths(std::vector<std::shared_ptr<const ompl::geometric::PathGeometric>> holders, std::size_t count);
        RawPaths(const RawPaths &) = delete;
        RawPaths &operator=(const RawPaths &) = delete;
        RawPaths(RawPaths &&other) noexcept;
        RawPaths &operator=(RawPaths &&other) noexcept;
        ~RawPaths();

        /// Adds a path of \p si through \p states, each a state of a holder's
        /// path, not copied; std::invalid_argument for paths that own their
        /// states or beyond the room made.
        void addView(const ompl::base::SpaceInformationPtr &si, const std::vector<const ompl::base::State *> &states);

        const std::vector<ompl::geometric::PathGeometric> &paths() const { return paths_; }
        std::size_t size() const { return paths_.size(); }
        bool empty() const { return paths_.empty(); }

    private:
        /// Empties the views' state lists, so that their destructors free nothing.
        void releaseViews();

        std::vector<ompl::geometric::PathGeometric> paths_;
        std::vector<std::shared_ptr<const ompl::geometric::PathGeometric>> holders_;
        /// Views never outgrow paths_'s capacity: growing, the vector would copy
        /// its paths (OMPL 1.5's PathGeometric has no move constructor) and so
        /// free the views' states.
        bool views_{false};
    };
} // namespace ctopprm
