#pragma once

#include <ctopprm/PathStage.h>
#include <ctopprm/PlannerStatistics.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <functional>
#include <limits>
#include <vector>

namespace ctopprm
{
    /// What the filtering stage needs of the planner's settings, filled by name.
    struct FilterSettings
    {
        double kappaS{};        ///< prune paths longer than kappaS x the shortest
        double uvdResolution{}; ///< Delta d of shortening and of the UVD check, resolved (> 0)
    };

    /// The first round prunes at this many times kappa_s x the shortest, the
    /// second at kappa_s itself: the second shortening still shortens, and a
    /// class within kappa_s once shortened twice (1s-3-1s's third, 1.72x the
    /// shortest against 1.8) was dropped in 17 of 100 runs by the first
    /// prune; with 1.1, in 5 (docs/benchmarks.md, "The first prune").
    constexpr double firstPruneSlack = 1.1;

    /// The post-processing CTopPRM shares with the paper's comparison methods
    /// (Algorithm 1, filterPaths): two rounds of shorten -> prune by kappa_s
    /// (the first by firstPruneSlack x kappa_s) -> keep the shortest path of
    /// each UVD class. Unlike the paper, the first round's shortening is one
    /// forward pull (pullEachSharing()), the second round tightens
    /// (tightenPath()) the classes it returns, and a path the prune would
    /// drop has its corners cut (the first round) or is tightened again (the
    /// second) before it is judged. The first round only drops the copies of
    /// a class: a path is tested (uvdDeformable()) against the two kept paths
    /// nearest it, and no others; the second tests every pair. The result is
    /// sorted shortest first, pairwise not UVD-deformable, and none is longer
    /// than kappaS x the first. Its UVD checks are counted in \p statistics;
    /// \p observer, when set, sees the paths after each step of each round.
    ///
    /// When \p ptc fires it returns the paths that had passed the filter so
    /// far (sorted, none longer than kappaS x the first), possibly none:
    /// interrupted in the second round, the first round's, told apart by its
    /// test only.
    std::vector<ompl::geometric::PathGeometric> filterPaths(const std::vector<ompl::geometric::PathGeometric> &paths,
                                                            const FilterSettings &settings,
                                                            const ompl::base::PlannerTerminationCondition &ptc,
                                                            PlannerStatistics &statistics,
                                                            const PathsObserver &observer = {});

    /// keepDistinct() tests every kept path in full.
    constexpr std::size_t everyKept = std::numeric_limits<std::size_t>::max();

    /// One class per path: keeps, shortest first, each path that is not
    /// UVD-deformable (uvdDeformable()) into one of the \p walkNearest kept
    /// paths nearest it (by the distances between their states at equal
    /// fractions of their lengths), all of them by default. A path with the
    /// same states as an earlier one, no path having been kept between them,
    /// joins what that one joined (or that one) unasked: the answers are the same, and \p statistics counts the
    /// UVD checks made. When \p ptc fires, the paths kept so far.
    std::vector<ompl::geometric::PathGeometric> keepDistinct(std::vector<ompl::geometric::PathGeometric> paths,
                                                             double uvdResolution,
                                                             const ompl::base::PlannerTerminationCondition &ptc,
                                                             PlannerStatistics &statistics,
                                                             std::size_t walkNearest = everyKept);

    /// Anytime planning: the classes of \p kept (one path each, from earlier
    /// rounds) together with those of \p found (a later round's filterPaths()).
    /// Both lists are filtered together as keepDistinct() does (shortest
    /// first, each path kept unless UVD-deformable into one kept before it;
    /// two of \p kept are not compared again), so the result is pairwise
    /// distinct. A kept path of \p found is a new class, shown to
    /// \p onNewClass, unless a path of \p kept was deformable into it. The
    /// result is sorted, shortest first, and pruned to kappaS x the
    /// shortest. When \p ptc fires, \p kept.
    std::vector<ompl::geometric::PathGeometric>
    mergeClasses(const std::vector<ompl::geometric::PathGeometric> &kept,
                 std::vector<ompl::geometric::PathGeometric> found, const FilterSettings &settings,
                 const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &statistics,
                 const std::function<void(const ompl::geometric::PathGeometric &)> &onNewClass);

    /// Drops paths longer than \p kappaS times the shortest of \p paths.
    void pruneLong(std::vector<ompl::geometric::PathGeometric> &paths, double kappaS);
} // namespace ctopprm
