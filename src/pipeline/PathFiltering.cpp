#include "pipeline/PathFiltering.h"

#include "pipeline/Deformation.h"
#include "pipeline/PathMoves.h"
#include "pipeline/PathSampling.h"
#include "pipeline/PathShortening.h"
#include "pipeline/SharedStatePaths.h"
#include "pipeline/StateArena.h"
#include "pipeline/StateDistance.h"
#include "pipeline/StatePool.h"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <optional>

namespace ctopprm
{
    namespace
    {
        /// Each path's length, once: a length is a pass over the path's states.
        std::vector<double> lengthsOf(const std::vector<ompl::geometric::PathGeometric> &paths)
        {
            std::vector<double> lengths;
            lengths.reserve(paths.size());
            for (const auto &p : paths)
                lengths.push_back(pathLength(p));
            return lengths;
        }

        /// The longest path a prune by \p kappaS keeps of paths of \p lengths (not empty).
        double pruneBound(const std::vector<double> &lengths, double kappaS)
        {
            return kappaS * *std::min_element(lengths.begin(), lengths.end());
        }

        /// The indices of paths of \p lengths, shortest first (ties in their order).
        std::vector<std::size_t> shortestFirst(const std::vector<double> &lengths)
        {
            std::vector<std::size_t> order(lengths.size());
            std::iota(order.begin(), order.end(), std::size_t{0});
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t x, std::size_t y) { return lengths[x] < lengths[y]; });
            return order;
        }

        std::vector<ompl::geometric::PathGeometric>
        tightenEach(const std::vector<ompl::geometric::PathGeometric> &paths, double uvdResolution,
                    const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool)
        {
            std::vector<ompl::geometric::PathGeometric> result;
            result.reserve(paths.size());
            for (std::size_t i = 0; i < paths.size() && !ptc; ++i)
            {
                auto tightened = tightenPath(paths[i], uvdResolution, ptc, pool);
                appendMoved(result, tightened);
            }
            return result;
        }

        /// A class is never pruned because a tightening stopped short of its
        /// shortest path: the paths beyond the bound are tightened again
        /// first.
        void tightenTheLongAgain(std::vector<ompl::geometric::PathGeometric> &paths, double kappaS,
                                 double uvdResolution, const ompl::base::PlannerTerminationCondition &ptc,
                                 StatePool &pool)
        {
            if (paths.empty())
                return;
            const auto lengths = lengthsOf(paths);
            const double bound = pruneBound(lengths, kappaS);
            std::vector<std::size_t> beyond;
            for (std::size_t i = 0; i < paths.size(); ++i)
                if (lengths[i] > bound)
                    beyond.push_back(i);
            std::vector<ompl::geometric::PathGeometric> beyondPaths;
            beyondPaths.reserve(beyond.size());
            for (const auto i : beyond)
                appendMoved(beyondPaths, paths[i]);
            auto tightened = tightenEach(beyondPaths, uvdResolution, ptc, pool);
            // An interrupted tightening leaves the rest as they were.
            for (std::size_t k = 0; k < beyond.size(); ++k)
            {
                swapStates(paths[beyond[k]], k < tightened.size() ? tightened[k] : beyondPaths[k]);
                pool.give(beyondPaths[k]);
            }
        }

        /// The first filtering round tests a candidate (in full, with the
        /// walk) against this many of the kept paths nearest it, and against
        /// no others.
        ///
        /// The first round needs only to drop the copies of a class before
        /// the second tightens what is left and tests every pair in full: a
        /// walk between two classes runs until it is stuck, a hundred chords
        /// on the building, and 97 % of the candidates deformable into a kept
        /// path are deformable into one of the two nearest. With two walks
        /// the building's filtering makes 44 % fewer checks and the classes
        /// found are unchanged on 4,800 windows runs and within a standard
        /// error on the poles and the building (docs/benchmarks.md, "Session
        /// 11"). The chords of equal fractions were asked of the others too
        /// until session 21: on 30 poles solves 33 of 7,332 such tests found a
        /// copy, on the building none, for a tenth of the filtering's motion
        /// checks and a third of its state checks; without them every windows
        /// and building run of 100 returns the same paths (docs/benchmarks.md,
        /// "Session 21").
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

        /// The kept paths' profiles and one candidate's, and the distances
        /// between them: the sum of the distances between two profiles'
        /// states at equal fractions. The kept profiles' states are copies
        /// in a StateArena (in R^n a block's coordinates side by side), read
        /// in one array: the profiles' work was a twentieth of a poles
        /// solve's instructions while each kept profile was a path of 16
        /// cloned states, read through its path and their pointers
        /// (docs/benchmarks.md, "Session 28").
        class Profiles
        {
        public:
            explicit Profiles(const ompl::base::SpaceInformationPtr &si) : si_(si), distance_(*si), kept_(si)
            {
                for (auto &state : candidate_)
                    state = si_->allocState();
            }
            ~Profiles()
            {
                for (auto *state : candidate_)
                    si_->freeState(state);
            }
            Profiles(const Profiles &) = delete;
            Profiles &operator=(const Profiles &) = delete;

            std::size_t size() const { return keptCounts_.size(); }

            /// Makes \p path's profile the candidate's (none for a path of no states).
            void writeCandidate(const ompl::geometric::PathGeometric &path)
            {
                candidateCount_ = path.getStateCount() == 0 ? 0 : profileSamples;
                if (candidateCount_ == 0)
                    return;
                const ArcLengthSamples samples(path, profileSamples);
                for (std::size_t k = 0; k < profileSamples; ++k)
                    samples.state(k, candidate_[k]);
            }

            /// Keeps the candidate's profile, as kept profile size() - 1.
            void keepCandidate()
            {
                keptCounts_.push_back(candidateCount_);
                keptStarts_.push_back(keptStates_.size());
                for (std::size_t k = 0; k < candidateCount_; ++k)
                    keptStates_.push_back(kept_.copy(candidate_[k]));
            }

            /// The distance between the candidate's profile and kept profile
            /// \p k, or a part of it past \p beyond: the sum is then past it
            /// too (every term is at least 0).
            double distance(std::size_t k, double beyond) const
            {
                if (keptCounts_[k] != candidateCount_)
                    return std::numeric_limits<double>::infinity();
                const ompl::base::State *const *kept = keptStates_.data() + keptStarts_[k];
                double sum = 0.0;
                for (std::size_t s = 0; s < candidateCount_ && !(sum > beyond); ++s)
                    sum += distance_(candidate_[s], kept[s]);
                return sum;
            }

        private:
            ompl::base::SpaceInformationPtr si_;
            StateDistance distance_;
            std::array<ompl::base::State *, profileSamples> candidate_{};
            std::size_t candidateCount_{0};
            StateArena kept_; ///< the kept profiles' states
            std::vector<const ompl::base::State *> keptStates_;
            std::vector<std::size_t> keptCounts_;
            std::vector<std::size_t> keptStarts_; ///< where each kept profile's states begin in keptStates_
        };

        /// Into \p nearest (emptied first), (profile distance, index) of the
        /// \p count kept profiles nearest the candidate's, nearest first,
        /// ties by index; kept profile k is left out when \p leftOut(k). A
        /// sum is stopped once it is past the count-th nearest found so far:
        /// most of the kept paths are far from a candidate (on the poles the
        /// search's own instructions fell by a sixth).
        template <typename LeftOut>
        void nearestProfiles(const Profiles &profiles, std::size_t count, const LeftOut &leftOut,
                             std::vector<std::pair<double, std::size_t>> &nearest)
        {
            nearest.clear();
            if (count == 0)
                return;
            for (std::size_t k = 0; k < profiles.size(); ++k)
            {
                if (leftOut(k))
                    continue;
                const bool full = nearest.size() == count;
                const double beyond = full ? nearest.back().first : std::numeric_limits<double>::infinity();
                const std::pair<double, std::size_t> entry{profiles.distance(k, beyond), k};
                if (full && !(entry < nearest.back()))
                    continue;
                if (full)
                    nearest.pop_back();
                nearest.insert(std::upper_bound(nearest.begin(), nearest.end(), entry), entry);
            }
        }

        /// Whether two paths have the same states, byte for byte in the
        /// space's serialization; false in a space that has none (OMPL's
        /// default serialization is empty, so it cannot tell states apart).
        class SameStates
        {
        public:
            explicit SameStates(const ompl::base::StateSpace &space)
                : space_(space), bytes_(space.getSerializationLength()), a_(bytes_), b_(bytes_)
            {}

            bool operator()(const ompl::geometric::PathGeometric &a, const ompl::geometric::PathGeometric &b)
            {
                if (bytes_ == 0 || a.getStateCount() != b.getStateCount())
                    return false;
                for (unsigned int i = 0; i < a.getStateCount(); ++i)
                {
                    space_.serialize(a_.data(), a.getState(i));
                    space_.serialize(b_.data(), b.getState(i));
                    if (a_ != b_)
                        return false;
                }
                return true;
            }

        private:
            const ompl::base::StateSpace &space_;
            std::size_t bytes_;
            std::vector<unsigned char> a_;
            std::vector<unsigned char> b_;
        };

        /// For each of \p count paths (\p pathOf(i) the i-th), the first in
        /// \p order with the same states (itself when none is). Such twins
        /// have the same length, so only runs of one length in \p order are
        /// compared.
        template <typename PathOf>
        std::vector<std::size_t> firstTwins(std::size_t count, const PathOf &pathOf, const std::vector<double> &lengths,
                                            const std::vector<std::size_t> &order)
        {
            std::vector<std::size_t> twin(count);
            std::iota(twin.begin(), twin.end(), std::size_t{0});
            if (count == 0)
                return twin;
            SameStates same(*pathOf(0).getSpaceInformation()->getStateSpace());
            for (std::size_t run = 0; run < order.size();)
            {
                std::size_t end = run + 1;
                while (end < order.size() && lengths[order[end]] == lengths[order[run]])
                    ++end;
                for (std::size_t i = run + 1; i < end; ++i)
                    for (std::size_t j = run; j < i; ++j)
                        if (twin[order[j]] == order[j] && same(pathOf(order[i]), pathOf(order[j])))
                        {
                            twin[order[i]] = order[j];
                            break;
                        }
                run = end;
            }
            return twin;
        }

        /// The candidates shortest first, each kept unless it is deformable
        /// into one of the \p walkNearest kept paths nearest it; a kept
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
                lengths.push_back(pathLength(c.path));
            const auto order = shortestFirst(lengths);
            // Many raw paths pull to the same path (on the poles 45 % of the
            // first round's candidates have an earlier twin, next to it in
            // the order): with no class kept since its first twin, a twin's
            // profile, nearest kept paths and answers are its first twin's,
            // and it is deformable into the class its first twin joined or
            // into the first twin itself, kept last (every chord between
            // twins has length 0; what was tested before it answered no).
            const auto twin = firstTwins(
                candidates.size(), [&](std::size_t i) -> const auto & { return candidates[i].path; }, lengths, order);
            struct Outcome
            {
                std::size_t keptAfter;             ///< the number of kept paths once decided
                std::optional<std::size_t> joined; ///< the kept path it is deformable into; none when kept
            };
            std::vector<std::optional<Outcome>> outcome(candidates.size());
            std::vector<std::size_t> kept;
            std::optional<Profiles> profiles;
            std::optional<StatePool> checkStates; ///< the UVD checks' scratch states
            std::vector<std::pair<double, std::size_t>> nearest;
            for (const auto index : order)
            {
                auto &candidate = candidates[index];
                const auto &first = outcome[twin[index]];
                std::optional<std::size_t> same;
                if (twin[index] != index && first && first->keptAfter == kept.size() &&
                    !(candidate.earlier && candidates[twin[index]].earlier))
                    same = first->joined ? *first->joined : kept.size() - 1;
                else
                {
                    if (!profiles)
                    {
                        profiles.emplace(candidate.path.getSpaceInformation());
                        checkStates.emplace(candidate.path.getSpaceInformation());
                    }
                    profiles->writeCandidate(candidate.path);
                    nearestProfiles(
                        *profiles, walkNearest,
                        [&](std::size_t k) { return candidate.earlier && candidates[kept[k]].earlier; }, nearest);
                    for (auto tried = nearest.begin(); tried != nearest.end(); ++tried)
                    {
                        const std::size_t k = tried->second;
                        const auto deformable =
                            uvdDeformable(candidate.path, candidates[kept[k]].path, uvdResolution, ptc, *checkStates);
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
                    if (!same)
                    {
                        kept.push_back(index);
                        profiles->keepCandidate();
                    }
                }
                if (same)
                {
                    auto &keptSame = candidates[kept[*same]];
                    keptSame.known = keptSame.known || candidate.known;
                }
                outcome[index] = Outcome{kept.size(), same};
            }
            return kept;
        }

        /// Drops each path with the same states as an earlier one, its
        /// states given to \p pool. A copy joins its twin's class or the twin
        /// itself, whatever is kept (every chord between them has length 0),
        /// and is pruned with it (one length): on the poles a third of the
        /// first round's pulls end as a copy of an earlier one. Asked later,
        /// among paths of one length, a copy could even be kept apart from
        /// its twin's class by the nearest kept paths it was tried against.
        void dropTwins(std::vector<ompl::geometric::PathGeometric> &paths, StatePool &pool)
        {
            const auto lengths = lengthsOf(paths);
            const auto order = shortestFirst(lengths);
            const auto twin = firstTwins(
                paths.size(), [&](std::size_t i) -> const auto & { return paths[i]; }, lengths, order);
            std::size_t kept = 0;
            for (std::size_t i = 0; i < paths.size(); ++i)
                if (twin[i] == i)
                    swapStates(paths[kept++], paths[i]);
                else
                    pool.give(paths[i]);
            paths.erase(paths.begin() + static_cast<std::ptrdiff_t>(kept), paths.end());
        }

        /// What a round shows its observer: the paths after each step. Empty
        /// when nothing observes the filtering, and then no views are made
        /// for it (on the poles 1 % of a solve's instructions).
        using RoundObserver = std::function<void(PathStage, const std::vector<ompl::geometric::PathGeometric> &)>;

        /// Shows \p paths to \p observe, if there is one.
        void show(const RoundObserver &observe, PathStage stage,
                  const std::vector<ompl::geometric::PathGeometric> &paths)
        {
            if (observe)
                observe(stage, paths);
        }

        /// Shows \p observe, if there is one, views of the paths \p paths points to.
        void showViews(const RoundObserver &observe, PathStage stage,
                       const std::vector<const ompl::geometric::PathGeometric *> &paths, StatePool &pool)
        {
            if (!observe)
                return;
            SharedStatePaths views(pool);
            views.paths().reserve(paths.size());
            for (const auto *p : paths)
                views.addView(*p);
            observe(stage, views.paths());
        }

        /// The first round: the steps of the second (filterPaths()) with a
        /// pull in place of the tightening, the corner cut in place of the
        /// second tightening (the paths it cannot bring back under \p bound
        /// left as they are) and keepDistinct() asking the firstRoundWalks
        /// nearest, \p observe shown the paths after each step. The pulls
        /// share their states (pullEachSharing()) and only the classes kept
        /// are copied: on the poles 21 of a solve's 322 pulls, on the
        /// building 17 of 202 (docs/benchmarks.md, "Session 22"). Nothing
        /// when \p ptc fires during the pulls.
        std::optional<std::vector<ompl::geometric::PathGeometric>>
        firstRound(const std::vector<ompl::geometric::PathGeometric> &raw, double bound, double uvdResolution,
                   const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &statistics, StatePool &pool,
                   const RoundObserver &observe)
        {
            SharedStatePaths pulled(pool);
            pullEachSharing(raw, uvdResolution, ptc, pool, pulled);
            const auto &pulls = pulled.paths();
            if (ptc)
                return std::nullopt;
            const auto pullLengths = lengthsOf(pulls);
            const auto twin = firstTwins(
                pulls.size(), [&](std::size_t i) -> const auto & { return pulls[i]; }, pullLengths,
                shortestFirst(pullLengths));
            std::vector<std::size_t> distinct;
            std::vector<double> lengths; ///< of the distinct pulls, then of their cuts
            for (std::size_t i = 0; i < pulls.size(); ++i)
                if (twin[i] == i)
                {
                    distinct.push_back(i);
                    lengths.push_back(pullLengths[i]);
                }
            if (distinct.empty())
            {
                show(observe, PathStage::shortened, {});
                show(observe, PathStage::pruned, {});
                return std::vector<ompl::geometric::PathGeometric>{};
            }
            // A class is never pruned because the pull stopped short of its
            // shortest path: the paths beyond the bound have their corners
            // cut first, but for those the cut cannot bring back under the
            // bound (cutCornersLowerBound()), which the prune drops anyway.
            const double cutBound = pruneBound(lengths, bound);
            const double hopeless = cutBound * (1.0 + 1e-9);
            SharedStatePaths beyond(pool);
            beyond.paths().reserve(distinct.size());
            std::vector<bool> isBeyond(pulls.size(), false);
            for (const auto i : distinct)
                if (pullLengths[i] > cutBound && cutCornersLowerBound(pulls[i], uvdResolution) <= hopeless)
                {
                    beyond.addView(pulls[i]);
                    isBeyond[i] = true;
                }
            auto cut = cutCornersEach(beyond.paths(), uvdResolution, ptc, pool);
            // Each distinct pull or its cut (an interrupted cut leaves the rest as they were).
            std::vector<const ompl::geometric::PathGeometric *> shortened;
            shortened.reserve(distinct.size());
            std::size_t cuts = 0;
            for (std::size_t k = 0; k < distinct.size(); ++k)
            {
                const std::size_t i = distinct[k];
                const bool wasCut = isBeyond[i] && cuts < cut.size();
                shortened.push_back(wasCut ? &cut[cuts] : &pulls[i]);
                if (wasCut)
                    lengths[k] = pathLength(cut[cuts]);
                cuts += isBeyond[i] ? 1 : 0;
            }
            showViews(observe, PathStage::shortened, shortened, pool);
            std::vector<const ompl::geometric::PathGeometric *> pruned;
            const double longest = pruneBound(lengths, bound);
            for (std::size_t k = 0; k < shortened.size(); ++k)
                if (lengths[k] <= longest)
                    pruned.push_back(shortened[k]);
            showViews(observe, PathStage::pruned, pruned, pool);
            // Candidates that view the pruned paths, emptied before they are destroyed.
            std::vector<Candidate> candidates;
            candidates.reserve(pruned.size());
            struct Release
            {
                std::vector<Candidate> &candidates;
                ~Release()
                {
                    for (auto &c : candidates)
                        c.path.getStates().clear();
                }
            } release{candidates};
            for (const auto *p : pruned)
            {
                candidates.push_back({ompl::geometric::PathGeometric(p->getSpaceInformation()), false, false});
                viewStates(candidates.back().path, *p);
            }
            const auto keptIndices = distinctShortestFirst(candidates, firstRoundWalks, uvdResolution, ptc, statistics);
            std::vector<ompl::geometric::PathGeometric> kept;
            kept.reserve(keptIndices.size());
            for (const auto k : keptIndices)
            {
                kept.emplace_back(candidates[k].path.getSpaceInformation());
                pool.assign(kept.back(), candidates[k].path);
            }
            for (auto &p : cut)
                pool.give(p);
            return kept;
        }

        /// The second round (filterPaths()) on the first round's \p classes,
        /// \p observe shown the paths after each step; nothing when \p ptc
        /// fires before it ends.
        std::optional<std::vector<ompl::geometric::PathGeometric>>
        secondRound(const std::vector<ompl::geometric::PathGeometric> &classes, const FilterSettings &settings,
                    const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &statistics, StatePool &pool,
                    const RoundObserver &observe)
        {
            auto tightened = tightenEach(classes, settings.uvdResolution, ptc, pool);
            if (ptc)
                return std::nullopt;
            dropTwins(tightened, pool);
            tightenTheLongAgain(tightened, settings.kappaS, settings.uvdResolution, ptc, pool);
            show(observe, PathStage::shortened, tightened);
            pruneLong(tightened, settings.kappaS);
            show(observe, PathStage::pruned, tightened);
            auto kept = keepDistinct(std::move(tightened), settings.uvdResolution, ptc, statistics);
            if (ptc)
                return std::nullopt;
            return kept;
        }
    } // namespace

    void pruneLong(std::vector<ompl::geometric::PathGeometric> &paths, double kappaS)
    {
        if (paths.empty())
            return;
        const auto lengths = lengthsOf(paths);
        const double longest = pruneBound(lengths, kappaS);
        std::size_t kept = 0;
        for (std::size_t i = 0; i < paths.size(); ++i)
            if (lengths[i] <= longest)
                swapStates(paths[kept++], paths[i]);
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

    std::vector<ompl::geometric::PathGeometric> filterPaths(const std::vector<ompl::geometric::PathGeometric> &paths,
                                                            const FilterSettings &settings,
                                                            const ompl::base::PlannerTerminationCondition &ptc,
                                                            PlannerStatistics &statistics,
                                                            const PathsObserver &observer)
    {
        auto roundObserver = [&observer](unsigned int round) -> RoundObserver {
            if (!observer)
                return {};
            return [&observer, round](PathStage stage, const auto &list) { observer(stage, round, list); };
        };
        const RoundObserver observeFirst = roundObserver(1);
        const RoundObserver observeSecond = roundObserver(2);
        StatePool pool(paths.empty() ? nullptr : paths.front().getSpaceInformation());
        // The first round pulls each raw path once: the classes it keeps are
        // shortened again, and a second pull of every raw path cost a quarter
        // of the building's filtering checks for the same classes
        // (docs/benchmarks.md, "One pull"). The second round's paths are the
        // classes returned: each is tightened. Before a prune, the first
        // round cuts the corners of the paths beyond its bound (cheap: a
        // corner against an obstacle costs one check, and most raw paths
        // there are far beyond it) and the second tightens them again. On
        // windows-1s-3-1s with its own kappa_s this keeps the third class in
        // 98 runs of 100 instead of 66 (docs/benchmarks.md, "Cut corners").
        auto first = firstRound(paths, firstPruneSlack * settings.kappaS, settings.uvdResolution, ptc, statistics, pool,
                                observeFirst);
        if (!first)
            return {};
        auto distinct = std::move(*first);
        show(observeFirst, PathStage::distinct, distinct);
        if (!ptc)
            if (auto second = secondRound(distinct, settings, ptc, statistics, pool, observeSecond))
            {
                show(observeSecond, PathStage::distinct, *second);
                return std::move(*second);
            }
        // Stopped early, the first round's classes: they were pruned with
        // slack, so pruned again at kappa_s itself (an interrupted second
        // round may have lost classes the first one kept).
        pruneLong(distinct, settings.kappaS);
        return distinct;
    }
} // namespace ctopprm
