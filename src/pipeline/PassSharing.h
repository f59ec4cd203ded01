#pragma once

#include "pipeline/PrefixTree.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <optional>
#include <vector>

namespace ctopprm
{
    /// \file
    /// A pass along each path of a list (a pull, a corner cut) that shares
    /// the work of the earlier paths: the raw paths of one cluster graph are
    /// its edges' paths joined end to end, so most begin as an earlier one
    /// does and end as another does. A pass whose steps read only the states
    /// before them replays an earlier pass on the common prefix; one whose
    /// steps read only what lies after a point goes on as an earlier pass did
    /// from the same point of a common suffix. Each pass records a trace of
    /// its steps for the later ones.

    /// An earlier pass over a path with a common prefix: its trace and
    /// result, and how many leading states the two paths share.
    template <typename Trace> struct EarlierPrefix
    {
        const Trace &trace;
        const ompl::geometric::PathGeometric &result;
        std::size_t commonStates;
    };

    /// Where a finished pass was at a point of its path: the path and the
    /// point's entry in its trace.
    struct TraceEntry
    {
        std::size_t path;
        std::size_t entry;
    };

    /// Values filed under suffix-tree nodes, each node's in the order they
    /// were filed: two flat arrays, where a std::map of places allocated a
    /// tree node per entry (a tenth of a poles solve's allocations).
    template <typename T> class FiledByNode
    {
    public:
        /// Files \p value under \p node, after the node's earlier values.
        void file(std::size_t node, const T &value)
        {
            if (node >= first_.size())
            {
                first_.resize(node + 1, none);
                last_.resize(node + 1, none);
            }
            entries_.push_back({value, none});
            const std::size_t added = entries_.size() - 1;
            (last_[node] == none ? first_[node] : entries_[last_[node]].next) = added;
            last_[node] = added;
        }

        /// The first value filed under \p node for which \p accept(value)
        /// holds, in the order filed; null when none does.
        template <typename Accept> const T *find(std::size_t node, Accept &&accept) const
        {
            for (std::size_t e = node < first_.size() ? first_[node] : none; e != none; e = entries_[e].next)
                if (accept(entries_[e].value))
                    return &entries_[e].value;
            return nullptr;
        }

    private:
        static constexpr std::size_t none = static_cast<std::size_t>(-1);

        struct Entry
        {
            T value;
            std::size_t next;
        };
        std::vector<std::size_t> first_; ///< each node's first entry, none when it has none
        std::vector<std::size_t> last_;  ///< each node's last entry
        std::vector<Entry> entries_;
    };

    /// The earlier finished passes, with the \p places of their points on
    /// the paths' suffixes, for a pass over a path whose states have the
    /// suffix-tree nodes \p nodes (PrefixTree::addSuffixes).
    template <typename Trace, typename Places> struct EarlierSuffixes
    {
        const std::vector<std::size_t> &nodes;
        const Places &places;
        const std::vector<std::optional<Trace>> &traces;
        const std::vector<ompl::geometric::PathGeometric> &results;
    };

    /// Runs \p pass(path, earlierPrefix, trace, earlierSuffixes, result) over
    /// each of \p paths in order, each writing its result into an empty path
    /// appended to \p results (empty, the caller's: views among the results
    /// are the caller's to release, whatever happens, and none is ever
    /// copied); after a finished pass (trace.finished) \p record(path, id,
    /// nodes, trace, places) adds its points to the places. Stops when \p
    /// ptc fires, with the results of the paths before.
    template <typename Trace, typename Places, typename Pass, typename Record>
    void eachSharingWork(const std::vector<ompl::geometric::PathGeometric> &paths,
                         const ompl::base::PlannerTerminationCondition &ptc, Pass &&pass, Record &&record,
                         std::vector<ompl::geometric::PathGeometric> &results)
    {
        PrefixTree prefixes;
        PrefixTree suffixes;
        Places places;
        std::vector<std::optional<Trace>> traces;
        // Growing, the vector would copy its paths, and views would free what they share.
        results.reserve(paths.size());
        traces.reserve(paths.size());
        for (std::size_t i = 0; i < paths.size() && !ptc; ++i)
        {
            const auto &path = paths[i];
            const auto match = prefixes.add(path, i);
            std::optional<EarlierPrefix<Trace>> earlier;
            if (match && traces[match->path])
                earlier.emplace(EarlierPrefix<Trace>{*traces[match->path], results[match->path], match->states});
            const auto nodes = suffixes.addSuffixes(path, i);
            const EarlierSuffixes<Trace, Places> later{nodes, places, traces, results};
            results.emplace_back(path.getSpaceInformation());
            Trace trace;
            pass(path, earlier, trace, later, results.back());
            traces.emplace_back();
            if (!trace.finished)
                continue;
            record(path, i, nodes, trace, places);
            traces.back() = std::move(trace);
        }
    }
} // namespace ctopprm
