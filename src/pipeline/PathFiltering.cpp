#include "pipeline/PathFiltering.h"

#include "pipeline/Deformation.h"
#include "pipeline/PathShortening.h"

#include <algorithm>

namespace ctopprm
{
    namespace
    {
        void sortByLength(std::vector<ompl::geometric::PathGeometric> &paths)
        {
            std::stable_sort(paths.begin(), paths.end(),
                             [](const auto &a, const auto &b) { return a.length() < b.length(); });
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
