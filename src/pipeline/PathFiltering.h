#pragma once

#include <ctopprm/PathStage.h>
#include <ctopprm/PlannerStatistics.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <vector>

namespace ctopprm
{
    /// What the filtering stage needs of the planner's settings, filled by name.
    struct FilterSettings
    {
        double kappaS{};        ///< prune paths longer than kappaS x the shortest
        double uvdResolution{}; ///< Delta d of shortening and of the UVD check, resolved (> 0)
    };

    /// The post-processing CTopPRM shares with the paper's comparison methods
    /// (Algorithm 1, filterPaths): two rounds of shorten -> prune by kappa_s
    /// -> keep the shortest path of each UVD class; the result is sorted
    /// shortest first, pairwise not UVD-deformable, and none is longer than
    /// kappaS x the first. Its UVD checks are counted in \p statistics; \p observer,
    /// when set, sees the paths after each step of each round.
    ///
    /// When \p ptc fires it returns the paths that had passed the filter so
    /// far (distinct, sorted), possibly none.
    std::vector<ompl::geometric::PathGeometric> filterPaths(std::vector<ompl::geometric::PathGeometric> paths,
                                                            const FilterSettings &settings,
                                                            const ompl::base::PlannerTerminationCondition &ptc,
                                                            PlannerStatistics &statistics,
                                                            const PathsObserver &observer = {});

    /// One class per path: keeps, shortest first, each path that is not
    /// UVD-deformable into one already kept. When \p ptc fires, the paths
    /// kept so far.
    std::vector<ompl::geometric::PathGeometric> keepDistinct(std::vector<ompl::geometric::PathGeometric> paths,
                                                             double uvdResolution,
                                                             const ompl::base::PlannerTerminationCondition &ptc,
                                                             PlannerStatistics &statistics);

    /// Drops paths longer than \p kappaS times the shortest of \p paths.
    void pruneLong(std::vector<ompl::geometric::PathGeometric> &paths, double kappaS);
} // namespace ctopprm
