#pragma once

/// \file
/// The stages a multi-path planner's candidate paths pass, for observers that
/// follow where a class of paths is lost (a loss funnel).

#include <ompl/geometric/PathGeometric.h>

#include <functional>
#include <vector>

namespace ctopprm
{
    /// Where the candidate paths of a solve are.
    enum class PathStage
    {
        raw,       ///< as the path search found them
        shortened, ///< after a shortening pass of the filter, exact copies of an earlier path dropped
        pruned,    ///< after dropping those longer than kappa_s x the shortest
        distinct   ///< after keeping one path per UVD class
    };

    /// Called with the paths at each stage: raw once (round 0), then
    /// shortened, pruned and distinct in each filtering round (1 and 2).
    using PathsObserver =
        std::function<void(PathStage stage, unsigned int round, const std::vector<ompl::geometric::PathGeometric> &)>;
} // namespace ctopprm
