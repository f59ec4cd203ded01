#include "pipeline/Deformation.h"

#include "pipeline/CheckCounts.h"
#include "pipeline/Halving.h"

#include "pipeline/PathSampling.h"
#include "pipeline/PeriodicCheck.h"
#include "pipeline/StateDistance.h"
#include "pipeline/StatePool.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ctopprm
{
    namespace
    {
        /// The chords between the samples of two paths, the last few answers
        /// kept: a monotone walk asks for a chord only from two consecutive
        /// positions. Nothing of the order of the sample count is allocated:
        /// a fine check has hundreds of thousands of samples, and zeroing a
        /// table of them kept the termination condition waiting 3 ms (page
        /// faults; a map of every chord took 10 ms to free).
        class Chords
        {
        public:
            Chords(const ArcLengthSamples &a, const ArcLengthSamples &b, double uvdResolution,
                   const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool)
                : a_(a)
                , b_(b)
                , uvdResolution_(uvdResolution)
                , stop_(ptc, 32)
                , held_{PooledState(pool), PooledState(pool), PooledState(pool), PooledState(pool)}
                , states_{held_[0].get(), held_[1].get(), held_[2].get(), held_[3].get()}
                , hulls_(hullValidatorOf(*a.spaceInformation()))
                , distance_(*a.spaceInformation())
            {}
            Chords(const Chords &) = delete;
            Chords &operator=(const Chords &) = delete;

            /// Whether chord a[i]-b[j] is free; nothing once ptc has fired.
            std::optional<bool> free(std::size_t i, std::size_t j)
            {
                for (const auto &r : recent_)
                    if (r.i == i && r.j == j)
                        return r.free;
                if (stop_.fired())
                    return std::nullopt;
                // The walk's next chords share an end with the last one asked.
                if (i != endA_)
                    a_.state(i, states_[0]);
                if (j != endB_)
                    b_.state(j, states_[1]);
                endA_ = i;
                endB_ = j;
                const auto answer = visible(states_[0], states_[1]);
                if (answer)
                {
                    recent_[next_] = {i, j, *answer};
                    next_ = (next_ + 1) % recent_.size();
                }
                return answer;
            }

            bool hasHulls() const { return hulls_ != nullptr; }

            /// Whether the hull of a[i], a[i + s], b[j], b[j + s] is shown
            /// free, so every chord a[i + t]-b[j + t] (0 <= t <= s) is a free
            /// motion: their ends lie on the two segments between those
            /// corners. Nothing once ptc has fired.
            std::optional<bool> diagonalFree(std::size_t i, std::size_t j, std::size_t s)
            {
                if (stop_.fired())
                    return std::nullopt;
                endA_ = noEnd;
                endB_ = noEnd;
                a_.state(i, states_[0]);
                a_.state(i + s, states_[1]);
                b_.state(j + s, states_[2]);
                b_.state(j, states_[3]);
                return countedCheckHull(*hulls_, states_.data(), states_.size());
            }

        private:
            /// A chord no longer than uvdResolution (below the resolution of
            /// the check, whatever the validity of its ends: a path and a copy
            /// of it are one class), a free motion, or one whose points every
            /// uvdResolution are valid.
            std::optional<bool> visible(const ompl::base::State *p, const ompl::base::State *q)
            {
                const auto &si = *a_.spaceInformation();
                const double length = distance_(p, q);
                if (length <= uvdResolution_)
                    return true;
                if (countedCheckMotion(si, p, q))
                    return true;
                const auto pieces = static_cast<std::size_t>(std::ceil(length / uvdResolution_));
                bool interrupted = false;
                bool blocked = false;
                const std::size_t points = pieces + 1;
                auto test = [&](std::size_t at) {
                    interrupted = stop_.fired();
                    if (interrupted)
                        return false;
                    si.getStateSpace()->interpolate(p, q, static_cast<double>(at) / static_cast<double>(pieces),
                                                    states_[2]);
                    blocked = !countedIsValid(si, states_[2]);
                    if (blocked)
                        lastBlocked_ = static_cast<double>(at) / static_cast<double>(pieces);
                    return !blocked;
                };
                // First where the last blocked chord was blocked: the walk's
                // next chords lie beside it, across the same obstacle (the
                // building's filtering: half the points). Then coarse to fine
                // from the chord's middle: its ends lie on the paths, and an
                // obstacle between two classes is met near the middle (on the
                // building this halved the points a blocked chord costs). The
                // answer does not depend on the order.
                const auto hint =
                    lastBlocked_ < 0.0
                        ? points
                        : std::min(pieces,
                                   static_cast<std::size_t>(std::lround(lastBlocked_ * static_cast<double>(pieces))));
                if (hint == points || test(hint))
                    forEachCoarseToFine(points, [&](std::size_t k) {
                        const std::size_t at = (k + points / 2) % points;
                        return at == hint || test(at);
                    });
                if (interrupted)
                    return std::nullopt;
                return !blocked;
            }

            const ArcLengthSamples &a_;
            const ArcLengthSamples &b_;
            double uvdResolution_;
            PeriodicCheck stop_;
            /// A chord's ends and a point of it that is not a free motion, or a hull's corners.
            const std::array<PooledState, 4> held_;
            const std::array<ompl::base::State *, 4> states_;
            const HullValidator *hulls_; ///< the motion validator's hulls; null when it has none
            const StateDistance distance_;
            struct Tested
            {
                std::size_t i{std::numeric_limits<std::size_t>::max()};
                std::size_t j{std::numeric_limits<std::size_t>::max()};
                bool free{false};
            };
            std::array<Tested, 6> recent_{}; ///< the last answers, a ring
            std::size_t next_{0};
            double lastBlocked_{-1.0}; ///< the fraction of the last blocked chord's invalid point; -1 before any
            static constexpr std::size_t noEnd = std::numeric_limits<std::size_t>::max();
            std::size_t endA_{noEnd}; ///< the sample of a held in states_[0]
            std::size_t endB_{noEnd}; ///< the sample of b held in states_[1]
        };

        /// The fewest chords of equal steps put to one hull (besides the
        /// first): a hull costs a few motion checks.
        constexpr std::size_t minHullRun = 4;

        /// Whether every chord a[k]-b[k] (k < n) is free; nothing once ptc has
        /// fired. A chord on a run whose ends stay on one segment of each path
        /// is left to one hull of the run, tried when the first of its chords
        /// is asked (on the building a pass that finds every chord free made
        /// 72 motion checks chord by chord).
        std::optional<bool> equalFractionsFree(Chords &chords, const ArcLengthSamples &pa, const ArcLengthSamples &pb,
                                               std::size_t n)
        {
            // The runs whose hulls were tried, and whether each was shown free;
            // no more are tried once it is full.
            struct TriedRun
            {
                std::size_t first;
                std::size_t last;
                bool free;
            };
            std::array<TriedRun, 32> tried{};
            std::size_t triedCount = 0;
            auto shownFree = [&](std::size_t k) -> std::optional<bool> {
                for (std::size_t r = 0; r < triedCount; ++r)
                    if (tried[r].first <= k && k <= tried[r].last)
                        return tried[r].free;
                if (triedCount == tried.size())
                    return false;
                const auto [firstA, lastA] = pa.onSegment(k);
                const auto [firstB, lastB] = pb.onSegment(k);
                const std::size_t first = std::max(firstA, firstB);
                const std::size_t last = std::min(lastA, lastB);
                bool free = false;
                if (last - first >= minHullRun)
                {
                    const auto shown = chords.diagonalFree(first, first, last - first);
                    if (!shown)
                        return std::nullopt;
                    free = *shown;
                }
                tried[triedCount++] = {first, last, free};
                return free;
            };
            bool interrupted = false;
            bool blocked = false;
            forEachCoarseToFine(n, [&](std::size_t k) {
                if (chords.hasHulls())
                {
                    const auto shown = shownFree(k);
                    if (!shown)
                    {
                        interrupted = true;
                        return false;
                    }
                    if (*shown)
                        return true;
                }
                const auto free = chords.free(k, k);
                interrupted = !free;
                blocked = free == false;
                return free == true;
            });
            if (interrupted)
                return std::nullopt;
            return !blocked;
        }

        std::optional<bool> deformable(const ompl::geometric::PathGeometric &pathA,
                                       const ompl::geometric::PathGeometric &pathB, double uvdResolution, bool walk,
                                       const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool)
        {
            // Each path's arc lengths once: its length, the sample count and
            // the band read them (a path's length is a pass over its states).
            ArcLengthSamples samplesA(pathA, 2);
            ArcLengthSamples samplesB(pathB, 2);
            // The greedy walk breaks ties by which path it advances: the longer
            // path always plays a, so the answer does not depend on the order.
            const bool swap = samplesB.length() > samplesA.length();
            ArcLengthSamples &pa = swap ? samplesB : samplesA;
            ArcLengthSamples &pb = swap ? samplesA : samplesB;
            const double longest = pa.length();
            const auto n = std::max<std::size_t>(static_cast<std::size_t>(std::ceil(longest / uvdResolution)) + 1, 2);
            pa.resize(n);
            pb.resize(n);
            Chords chords(pa, pb, uvdResolution, ptc, pool);

            if (!walk)
                return equalFractionsFree(chords, pa, pb, n);

            // A monotone walk from (0, 0) to (n-1, n-1): the diagonal step first,
            // then the step that brings the two back towards equal fractions.
            // Taking the diagonal whenever its chord is free, it finds every
            // pair whose chords of equal fractions are all free: a pass over
            // them first cost a few checks each pair it did not find, most of
            // the filtering's (poles -3.8 % instructions a solve without it;
            // docs/benchmarks.md, "Session 21").
            const auto band =
                static_cast<std::size_t>(std::ceil(std::abs(pa.length() - pb.length()) / uvdResolution)) + 1;
            std::size_t i = 0;
            std::size_t j = 0;
            // Where the walk would step along the diagonal chord by chord,
            // one hull may show every chord of the run free, and the walk
            // takes the diagonal whenever its chord is free, so it moves as
            // it would have. A hull costs a few motion checks, so only runs
            // of minHullRun chords or more are tried, and none again inside
            // a run whose hull was not shown free.
            std::size_t hullsFrom = chords.hasHulls() ? 0 : n;
            // The last samples of the segments that hold a[i] and b[j]: a
            // hull's chords have their ends on one segment of each path.
            std::size_t segmentEndA = chords.hasHulls() ? pa.onSegment(0).second : 0;
            std::size_t segmentEndB = chords.hasHulls() ? pb.onSegment(0).second : 0;
            while (i + 1 < n || j + 1 < n)
            {
                if (i >= hullsFrom)
                {
                    if (i > segmentEndA)
                        segmentEndA = pa.onSegment(i).second;
                    if (j > segmentEndB)
                        segmentEndB = pb.onSegment(j).second;
                    const std::size_t run = std::min(segmentEndA - i, segmentEndB - j);
                    if (run >= minHullRun)
                    {
                        const auto free = chords.diagonalFree(i, j, run);
                        if (!free)
                            return std::nullopt;
                        if (*free)
                        {
                            i += run;
                            j += run;
                            continue;
                        }
                        // A refused run is halved while its first part is
                        // shown free, as the pull halves a refused fan.
                        const auto shown = halveRefused(0, run, minHullRun, [&](std::size_t from, std::size_t to) {
                            return chords.diagonalFree(i + from, j + from, to - from);
                        });
                        if (!shown)
                            return std::nullopt;
                        const std::size_t reach = *shown;
                        hullsFrom = i + run;
                        if (reach > 0)
                        {
                            i += reach;
                            j += reach;
                            continue;
                        }
                    }
                }
                const std::pair<std::size_t, std::size_t> advanceA{i + 1, j};
                const std::pair<std::size_t, std::size_t> advanceB{i, j + 1};
                // Past the last sample of either, the diagonal step is skipped as out of range.
                const std::array<std::pair<std::size_t, std::size_t>, 3> steps{
                    std::make_pair(i + 1, j + 1), i <= j ? advanceA : advanceB, i <= j ? advanceB : advanceA};
                bool moved = false;
                for (const auto &[ni, nj] : steps)
                {
                    if (ni >= n || nj >= n || (ni > nj ? ni - nj : nj - ni) > band)
                        continue;
                    const auto free = chords.free(ni, nj);
                    if (!free)
                        return std::nullopt;
                    if (*free)
                    {
                        i = ni;
                        j = nj;
                        moved = true;
                        break;
                    }
                }
                if (!moved)
                    return false;
            }
            return true;
        }
    } // namespace

    std::optional<bool> uvdDeformable(const ompl::geometric::PathGeometric &a, const ompl::geometric::PathGeometric &b,
                                      double uvdResolution, const ompl::base::PlannerTerminationCondition &ptc,
                                      StatePool &pool)
    {
        return deformable(a, b, uvdResolution, true, ptc, pool);
    }

    std::optional<bool> uvdDeformable(const ompl::geometric::PathGeometric &a, const ompl::geometric::PathGeometric &b,
                                      double uvdResolution, const ompl::base::PlannerTerminationCondition &ptc)
    {
        StatePool pool(a.getSpaceInformation());
        return uvdDeformable(a, b, uvdResolution, ptc, pool);
    }

    std::optional<bool> uvdEqualFractionsFree(const ompl::geometric::PathGeometric &a,
                                              const ompl::geometric::PathGeometric &b, double uvdResolution,
                                              const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool)
    {
        return deformable(a, b, uvdResolution, false, ptc, pool);
    }

    std::optional<bool> uvdEqualFractionsFree(const ompl::geometric::PathGeometric &a,
                                              const ompl::geometric::PathGeometric &b, double uvdResolution,
                                              const ompl::base::PlannerTerminationCondition &ptc)
    {
        StatePool pool(a.getSpaceInformation());
        return uvdEqualFractionsFree(a, b, uvdResolution, ptc, pool);
    }
} // namespace ctopprm
