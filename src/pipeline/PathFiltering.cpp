#include "pipeline/PathFiltering.h"

#include "pipeline/Deformation.h"
#include "pipeline/PathShortening.h"

#include <algorithm>
#include <optional>

namespace ctopprm
{
    namespace
    {
        void sortByLength(std::vector<ompl::geometric::PathGeometric> &paths)
        {
            std::stable_sort(paths.begin(), paths.end(),
                             [](const auto &a, const auto &b) { return a.length() < b.length(); });
        }

        std::vector<ompl::geometric::PathGeometric> finishMerge(std::vector<ompl::geometric::PathGeometric> paths,
                                                                double kappaS)
        {
            sortByLength(paths);
            pruneLong(paths, kappaS);
            return paths;
        }
    } // namespace

    void pruneLong(std::vector<ompl::geometric::PathGeometric> &paths, double kappaS)
    {
        if (paths.empty())
            return;
        double shortest = paths.front().length();
        for (const auto &p : paths)
            shortest = std::min(shortest, p.length());
        paths.erase(
            std::remove_if(paths.begin(), paths.end(), [&](const auto &p) { return p.length() > kappaS * shortest; }),
            paths.end());
    }

    std::vector<ompl::geometric::PathGeometric> keepDistinct(std::vector<ompl::geometric::PathGeometric> paths,
                                                             double uvdResolution,
                                                             const ompl::base::PlannerTerminationCondition &ptc,
                                                             PlannerStatistics &statistics)
    {
        sortByLength(paths);
        std::vector<ompl::geometric::PathGeometric> kept;
        for (auto &candidate : paths)
        {
            bool distinct = true;
            for (const auto &k : kept)
            {
                const auto deformable = uvdDeformable(candidate, k, uvdResolution, ptc);
                statistics.add(Statistic::uvdChecks, 1);
                if (!deformable)
                    return kept;
                if (*deformable)
                {
                    distinct = false;
                    break;
                }
            }
            if (ptc)
                break;
            if (distinct)
                kept.push_back(std::move(candidate));
        }
        return kept;
    }

    std::vector<ompl::geometric::PathGeometric>
    mergeClasses(const std::vector<ompl::geometric::PathGeometric> &kept,
                 std::vector<ompl::geometric::PathGeometric> found, const FilterSettings &settings,
                 const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &statistics,
                 const std::function<void(const ompl::geometric::PathGeometric &)> &onNewClass)
    {
        // keepDistinct() over both lists, shortest first, so the result is
        // pairwise distinct; a path is of a known class when it is an earlier
        // one or an earlier one was deformable into it.
        struct Candidate
        {
            ompl::geometric::PathGeometric path;
            bool earlier; ///< one of kept
            bool known;   ///< of a class kept before this round
        };
        std::vector<Candidate> candidates;
        for (const auto &p : kept)
            candidates.push_back({p, true, true});
        for (auto &p : found)
            candidates.push_back({std::move(p), false, false});
        std::stable_sort(candidates.begin(), candidates.end(),
                         [](const auto &x, const auto &y) { return x.path.length() < y.path.length(); });
        std::vector<Candidate> merged;
        for (auto &candidate : candidates)
        {
            std::optional<std::size_t> sameClass;
            for (std::size_t k = 0; k < merged.size() && !sameClass; ++k)
            {
                // Two earlier classes were told apart by the round that kept them.
                if (candidate.earlier && merged[k].earlier)
                    continue;
                const auto deformable = uvdDeformable(candidate.path, merged[k].path, settings.uvdResolution, ptc);
                statistics.add(Statistic::uvdChecks, 1);
                if (!deformable)
                    break;
                if (*deformable)
                    sameClass = k;
            }
            // Unfinished, the round adds nothing.
            if (ptc)
                return kept;
            if (sameClass)
                merged[*sameClass].known = merged[*sameClass].known || candidate.known;
            else
                merged.push_back(std::move(candidate));
        }
        std::vector<ompl::geometric::PathGeometric> result;
        for (auto &m : merged)
        {
            if (!m.known && onNewClass)
                onNewClass(m.path);
            result.push_back(std::move(m.path));
        }
        return finishMerge(std::move(result), settings.kappaS);
    }

    std::vector<ompl::geometric::PathGeometric> filterPaths(std::vector<ompl::geometric::PathGeometric> paths,
                                                            const FilterSettings &settings,
                                                            const ompl::base::PlannerTerminationCondition &ptc,
                                                            PlannerStatistics &statistics,
                                                            const PathsObserver &observer)
    {
        auto observe = [&observer](PathStage stage, unsigned int round, const auto &list) {
            if (observer)
                observer(stage, round, list);
        };
        std::vector<ompl::geometric::PathGeometric> distinct;
        const std::vector<ompl::geometric::PathGeometric> *input = &paths;
        for (unsigned int round = 1; round <= 2; ++round)
        {
            std::vector<ompl::geometric::PathGeometric> shortened;
            for (const auto &p : *input)
            {
                if (ptc)
                    return distinct;
                shortened.push_back(shortenPath(p, settings.uvdResolution, ptc));
            }
            observe(PathStage::shortened, round, shortened);
            pruneLong(shortened, settings.kappaS);
            observe(PathStage::pruned, round, shortened);
            auto kept = keepDistinct(std::move(shortened), settings.uvdResolution, ptc, statistics);
            // An interrupted second round may have lost classes the first one kept.
            if (ptc && round > 1)
                return distinct;
            distinct = std::move(kept);
            observe(PathStage::distinct, round, distinct);
            input = &distinct;
            if (ptc)
                return distinct;
        }
        return distinct;
    }
} // namespace ctopprm
