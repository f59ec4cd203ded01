#include "pipeline/PathFiltering.h"

#include "pipeline/Deformation.h"
#include "pipeline/PathMoves.h"
#include "pipeline/PathSampling.h"
#include "pipeline/PathShortening.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <optional>

namespace ctopprm
{
    namespace
    {
        double shortestLength(const std::vector<ompl::geometric::PathGeometric> &paths)
        {
            double shortest = paths.front().length();
            for (const auto &p : paths)
                shortest = std::min(shortest, p.length());
            return shortest;
        }

        /// A shortening of every path of a list, in its order; fewer paths when ptc fired.
        using Shortening =
            std::vector<ompl::geometric::PathGeometric> (*)(const std::vector<ompl::geometric::PathGeometric> &, double,
                                                            const ompl::base::PlannerTerminationCondition &);

        std::vector<ompl::geometric::PathGeometric>
        tightenEach(const std::vector<ompl::geometric::PathGeometric> &paths, double uvdResolution,
                    const ompl::base::PlannerTerminationCondition &ptc)
        {
            std::vector<ompl::geometric::PathGeometric> result;
            result.reserve(paths.size());
            for (std::size_t i = 0; i < paths.size() && !ptc; ++i)
            {
                auto tightened = tightenPath(paths[i], uvdResolution, ptc);
                appendMoved(result, tightened);
            }
            return result;
        }

        /// A second shortening of a round, and a length none of its results
        /// is shorter than (0 when nothing better is known).
        struct Reshortening
        {
            Shortening shorten;
            double (*lowerBound)(const ompl::geometric::PathGeometric &, double uvdResolution);
        };

        double noLowerBound(const ompl::geometric::PathGeometric &, double)
        {
            return 0.0;
        }

        /// A class is never pruned because the pull stopped short of its
        /// shortest path: the paths beyond the bound are given \p again
        /// first, but for those it cannot bring back under the bound, which
        /// the prune drops whether shortened again or not.
        void shortenTheLongAgain(std::vector<ompl::geometric::PathGeometric> &paths, double kappaS,
                                 const Reshortening &again, double uvdResolution,
                                 const ompl::base::PlannerTerminationCondition &ptc)
        {
            if (paths.empty())
                return;
            const double bound = kappaS * shortestLength(paths);
            // The slack covers the rounding of the two ways a length is summed.
            const double hopeless = bound * (1.0 + 1e-9);
            std::vector<std::size_t> beyond;
            for (std::size_t i = 0; i < paths.size(); ++i)
                if (paths[i].length() > bound && again.lowerBound(paths[i], uvdResolution) <= hopeless)
                    beyond.push_back(i);
            std::vector<ompl::geometric::PathGeometric> beyondPaths;
            beyondPaths.reserve(beyond.size());
            for (const auto i : beyond)
                appendMoved(beyondPaths, paths[i]);
            auto shortened = again.shorten(beyondPaths, uvdResolution, ptc);
            // An interrupted shortening leaves the rest as they were.
            for (std::size_t k = 0; k < beyond.size(); ++k)
                swapStates(paths[beyond[k]], k < shortened.size() ? shortened[k] : beyondPaths[k]);
        }

        /// The first filtering round tests in full (with the walk) this many
        /// of the kept paths nearest a candidate, and only the chords of
        /// equal fractions on the others.
        ///
        /// The first round needs only to drop the copies of a class before
        /// the second tightens what is left and tests every pair in full: a
        /// walk between two classes runs until it is stuck, a hundred chords
        /// on the building, where a blocked chord of equal fractions is met
        /// after a few, and 97 % of the candidates deformable into a kept path
        /// are deformable into one of the two nearest. With two walks the
        /// building's filtering makes 44 % fewer checks and the classes found
        /// are unchanged on 4,800 windows runs and within a standard error on
        /// the poles and the building (docs/benchmarks.md, "Session 11").
        constexpr std::size_t firstRoundWalks = 2;

        struct Candidate
        {
            ompl::geometric::PathGeometric path;
            bool earlier; ///< two earlier classes were told apart by the round that kept them
            bool known;   ///< of a class kept before this round
        };

        /// Takes \p path's states into a new candidate found this round (room reserved).
        void addCandidate(std::vector<Candidate> &candidates, ompl::geometric::PathGeometric &path)
        {
            candidates.push_back({ompl::geometric::PathGeometric(path.getSpaceInformation()), false, false});
            swapStates(candidates.back().path, path);
        }

        /// A path's states at this many evenly spaced arc-length fractions:
        /// enough to tell which kept paths run beside a candidate.
        constexpr std::size_t profileSamples = 16;

        ompl::geometric::PathGeometric profileOf(const ompl::geometric::PathGeometric &path)
        {
            const auto &si = path.getSpaceInformation();
            ompl::geometric::PathGeometric profile(si);
            if (path.getStateCount() == 0)
                return profile;
            const ArcLengthSamples samples(path, profileSamples);
            ompl::base::State *state = si->allocState();
            for (std::size_t k = 0; k < samples.size(); ++k)
            {
                samples.state(k, state);
                profile.append(state);
            }
            si->freeState(state);
            return profile;
        }

        /// The sum of the distances between two profiles' states at equal fractions.
        double profileDistance(const ompl::geometric::PathGeometric &a, const ompl::geometric::PathGeometric &b)
        {
            if (a.getStateCount() != b.getStateCount())
                return std::numeric_limits<double>::infinity();
            const auto &si = a.getSpaceInformation();
            double sum = 0.0;
            for (unsigned int k = 0; k < a.getStateCount(); ++k)
                sum += si->distance(a.getState(k), b.getState(k));
            return sum;
        }

        /// The candidates shortest first, each kept unless it is deformable
        /// into one kept before it (in full for the \p walkNearest kept
        /// paths nearest it, by equal fractions for the others); a kept
        /// candidate becomes known when a known one is deformable into it.
        /// Returns the indices of those kept, shortest first. Once ptc fires
        /// it stops, with the candidates kept so far.
        ///
        /// A candidate is tried against the kept paths nearest to it first
        /// (by their profiles): most candidates are of a class kept already,
        /// and a check that fails costs chords, so on the poles this made 4
        /// of 5 UVD checks unnecessary (docs/benchmarks.md, "Nearest kept
        /// path first"). Which paths are kept depends on the order only
        /// through which kept paths are the nearest \p walkNearest.
        std::vector<std::size_t> distinctShortestFirst(std::vector<Candidate> &candidates, std::size_t walkNearest,
                                                       double uvdResolution,
                                                       const ompl::base::PlannerTerminationCondition &ptc,
                                                       PlannerStatistics &statistics)
        {
            std::vector<double> lengths;
            lengths.reserve(candidates.size());
            for (const auto &c : candidates)
                lengths.push_back(c.path.length());
            std::vector<std::size_t> order(candidates.size());
            std::iota(order.begin(), order.end(), std::size_t{0});
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t x, std::size_t y) { return lengths[x] < lengths[y]; });
            std::vector<std::size_t> kept;
            std::vector<ompl::geometric::PathGeometric> keptProfiles;
            keptProfiles.reserve(candidates.size());
            std::vector<std::pair<double, std::size_t>> nearest;
            for (const auto index : order)
            {
                auto &candidate = candidates[index];
                auto profile = profileOf(candidate.path);
                nearest.clear();
                for (std::size_t k = 0; k < kept.size(); ++k)
                    if (!(candidate.earlier && candidates[kept[k]].earlier))
                        nearest.emplace_back(profileDistance(profile, keptProfiles[k]), k);
                std::sort(nearest.begin(), nearest.end());
                std::optional<std::size_t> same;
                for (std::size_t tried = 0; tried < nearest.size(); ++tried)
                {
                    const std::size_t k = nearest[tried].second;
                    const auto &other = candidates[kept[k]].path;
                    const auto deformable = tried < walkNearest
                                                ? uvdDeformable(candidate.path, other, uvdResolution, ptc)
                                                : uvdEqualFractionsFree(candidate.path, other, uvdResolution, ptc);
                    statistics.add(Statistic::uvdChecks, 1);
                    if (!deformable)
                        break;
                    if (*deformable)
                    {
                        same = k;
                        break;
                    }
                }
                if (ptc)
                    break;
                if (same)
                {
                    auto &keptSame = candidates[kept[*same]];
                    keptSame.known = keptSame.known || candidate.known;
                }
                else
                {
                    kept.push_back(index);
                    appendMoved(keptProfiles, profile);
                }
            }
            return kept;
        }
    } // namespace

    void pruneLong(std::vector<ompl::geometric::PathGeometric> &paths, double kappaS)
    {
        if (paths.empty())
            return;
        const double shortest = shortestLength(paths);
        std::size_t kept = 0;
        for (auto &p : paths)
            if (p.length() <= kappaS * shortest)
                swapStates(paths[kept++], p);
        paths.erase(paths.begin() + static_cast<std::ptrdiff_t>(kept), paths.end());
    }

    std::vector<ompl::geometric::PathGeometric> keepDistinct(std::vector<ompl::geometric::PathGeometric> paths,
                                                             double uvdResolution,
                                                             const ompl::base::PlannerTerminationCondition &ptc,
                                                             PlannerStatistics &statistics, std::size_t walkNearest)
    {
        std::vector<Candidate> candidates;
        candidates.reserve(paths.size());
        for (auto &p : paths)
            addCandidate(candidates, p);
        const auto keptIndices = distinctShortestFirst(candidates, walkNearest, uvdResolution, ptc, statistics);
        std::vector<ompl::geometric::PathGeometric> kept;
        kept.reserve(keptIndices.size());
        for (const auto k : keptIndices)
            appendMoved(kept, candidates[k].path);
        return kept;
    }

    std::vector<ompl::geometric::PathGeometric>
    mergeClasses(const std::vector<ompl::geometric::PathGeometric> &kept,
                 std::vector<ompl::geometric::PathGeometric> found, const FilterSettings &settings,
                 const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &statistics,
                 const std::function<void(const ompl::geometric::PathGeometric &)> &onNewClass)
    {
        std::vector<Candidate> candidates;
        candidates.reserve(kept.size() + found.size());
        for (const auto &p : kept)
            candidates.push_back({p, true, true});
        for (auto &p : found)
            addCandidate(candidates, p);
        const auto merged = distinctShortestFirst(candidates, everyKept, settings.uvdResolution, ptc, statistics);
        // Unfinished, the round adds nothing.
        if (ptc)
            return kept;
        std::vector<ompl::geometric::PathGeometric> result;
        result.reserve(merged.size());
        for (const auto m : merged)
        {
            if (!candidates[m].known && onNewClass)
                onNewClass(candidates[m].path);
            appendMoved(result, candidates[m].path);
        }
        // Kept shortest first already.
        pruneLong(result, settings.kappaS);
        return result;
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
        // Stopped early, the first round's classes: they were pruned with
        // slack, so pruned again at kappa_s itself.
        auto stoppedEarly = [&]() {
            pruneLong(distinct, settings.kappaS);
            return std::move(distinct);
        };
        const std::vector<ompl::geometric::PathGeometric> *input = &paths;
        for (unsigned int round = 1; round <= 2; ++round)
        {
            // The first round pulls each raw path once: the classes it keeps
            // are shortened again, and a second pull of every raw path cost a
            // quarter of the building's filtering checks for the same classes
            // (docs/benchmarks.md, "One pull"). The second round's paths are
            // the classes returned: each is tightened. Before a prune, the first
            // round cuts the corners of the paths beyond its bound (cheap: a
            // corner against an obstacle costs one check, and most raw paths
            // there are far beyond it) and the second tightens them again. On
            // windows-1s-3-1s with its own kappa_s this keeps the third class
            // in 98 runs of 100 instead of 66 (docs/benchmarks.md, "Cut
            // corners").
            const Shortening shorten = round > 1 ? tightenEach : pullEach;
            const Reshortening again = round > 1 ? Reshortening{tightenEach, noLowerBound}
                                                 : Reshortening{cutCornersEach, cutCornersLowerBound};
            auto shortened = shorten(*input, settings.uvdResolution, ptc);
            if (ptc)
                return stoppedEarly();
            const double bound = round > 1 ? settings.kappaS : firstPruneSlack * settings.kappaS;
            shortenTheLongAgain(shortened, bound, again, settings.uvdResolution, ptc);
            observe(PathStage::shortened, round, shortened);
            pruneLong(shortened, bound);
            observe(PathStage::pruned, round, shortened);
            auto kept = keepDistinct(std::move(shortened), settings.uvdResolution, ptc, statistics,
                                     round > 1 ? everyKept : firstRoundWalks);
            // An interrupted second round may have lost classes the first one kept.
            if (ptc && round > 1)
                return stoppedEarly();
            distinct = std::move(kept);
            observe(PathStage::distinct, round, distinct);
            input = &distinct;
            if (ptc)
                return stoppedEarly();
        }
        return distinct;
    }
} // namespace ctopprm
