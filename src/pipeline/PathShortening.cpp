#include "pipeline/PathShortening.h"

#include "pipeline/CheckCounts.h"
#include "pipeline/Halving.h"
#include "pipeline/PassSharing.h"
#include "pipeline/PathMoves.h"
#include "pipeline/PathSampling.h"
#include "pipeline/PeriodicCheck.h"
#include "pipeline/SharedStatePaths.h"
#include "pipeline/StateDistance.h"
#include "pipeline/StatePool.h"

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

namespace ctopprm
{
    namespace
    {
        /// What a pull did at each anchor: a path whose dense points begin
        /// as this path's do gets the same anchors as long as the point that
        /// ended an anchor's reach is one of those common points.
        struct PullTrace
        {
            struct Anchor
            {
                std::size_t dense;        ///< the anchor's dense point
                std::size_t blocked;      ///< the first point past its reach (the count of points at the end)
                std::size_t resultStates; ///< the result's states once the reach's end was added
            };
            /// Inline for a pull's usual few (a pull made an allocation for them each).
            boost::container::small_vector<Anchor, 16> anchors;
            bool finished{false};
        };

        using EarlierPull = EarlierPrefix<PullTrace>;

        /// How a pull writes its result's states: copies taken from the pool
        /// (a path that owns its states), or, given \p shared, the states of
        /// the paths it reads as they are and copies held by \p shared for
        /// the states it makes.
        class ResultStates
        {
        public:
            ResultStates(StatePool &pool, SharedStatePaths *shared) : pool_(pool), shared_(shared) {}

            /// Appends \p state, a scratch state of the pull's own.
            void appendMade(ompl::geometric::PathGeometric &result, const ompl::base::State *state)
            {
                if (shared_)
                    result.getStates().push_back(shared_->hold(state));
                else
                    pool_.append(result, state);
            }
            /// Appends \p state, a state of a path the pull reads (its input or an earlier result).
            void appendRead(ompl::geometric::PathGeometric &result, const ompl::base::State *state)
            {
                if (shared_)
                    result.getStates().push_back(const_cast<ompl::base::State *>(state));
                else
                    pool_.append(result, state);
            }
            /// Makes \p result a path through \p path's states.
            void assign(ompl::geometric::PathGeometric &result, const ompl::geometric::PathGeometric &path)
            {
                if (shared_)
                {
                    result.getStates().clear();
                    viewStates(result, path);
                }
                else
                    pool_.assign(result, path);
            }

        private:
            StatePool &pool_;
            SharedStatePaths *shared_;
        };

        /// A fan is put to a HullValidator when it spans this many points
        /// past the reach: a certificate costs about as much as a few motion
        /// checks, and one that fails is spent.
        constexpr std::size_t minFanPoints = 2;

        /// An anchor's place on the paths' common suffixes: the suffix-tree
        /// node of its segment's first vertex (the node it is filed under),
        /// and its offset among that segment's dense points. From an anchor
        /// a pull reads only the path after it, so two pulls with an anchor
        /// at one place go on alike.
        struct AnchorPlace
        {
            std::size_t offset;
            TraceEntry entry;
        };

        /// The earlier pulls' anchors by their places.
        using AnchorPlaces = FiledByNode<AnchorPlace>;
        using EarlierAnchors = EarlierSuffixes<PullTrace, AnchorPlaces>;

        /// Appends to \p result and \p trace what the earlier pull did from
        /// its anchor \p from on, for this pull's anchor at dense point \p anchor.
        void continueAsEarlier(const EarlierAnchors &earlier, const TraceEntry &from, std::size_t anchor,
                               ompl::geometric::PathGeometric &result, PullTrace &trace, ResultStates &out)
        {
            const auto &anchors = earlier.traces[from.path]->anchors;
            const auto &done = earlier.results[from.path];
            const std::size_t kept = from.entry == 0 ? 1 : anchors[from.entry - 1].resultStates;
            const std::size_t have = result.getStateCount();
            for (std::size_t k = kept; k < done.getStateCount(); ++k)
                out.appendRead(result, done.getState(static_cast<unsigned int>(k)));
            // Both paths end with the same dense points: indices shift by
            // where the anchor is on each.
            for (std::size_t e = from.entry; e < anchors.size(); ++e)
                trace.anchors.push_back({anchors[e].dense - anchors[from.entry].dense + anchor,
                                         anchors[e].blocked - anchors[from.entry].dense + anchor,
                                         anchors[e].resultStates - kept + have});
        }

        /// One greedy pass from the path's first state to its last. A point
        /// becomes an anchor only as the end of a motion that passed
        /// checkMotion, which checks the end state too, so the dense points
        /// need no validity check of their own. With \p earlier, the anchors
        /// it shares are copied, not checked again; with \p later, an anchor
        /// at the place of an earlier pull's goes on as that pull did; \p
        /// trace receives this pass's anchors. \p dense are the path's points
        /// every uvdResolution.
        void pull(const ompl::geometric::PathGeometric &path, const DensePoints &dense,
                  const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool, ResultStates &out,
                  const std::optional<EarlierPull> &earlier, PullTrace &trace, const EarlierAnchors *later,
                  ompl::geometric::PathGeometric &result)
        {
            const auto &si = path.getSpaceInformation();
            const StateDistance distance(*si);
            const std::size_t m = dense.size();
            if (m == 0)
                return;
            // A pull seldom keeps more states than it was given.
            result.getStates().reserve(path.getStateCount());
            const PooledState anchorHolder(pool);
            const PooledState nextHolder(pool);
            ompl::base::State *anchorState = anchorHolder.get();
            ompl::base::State *next = nextHolder.get();
            // The motions from the anchor to the points of one segment of the
            // path sweep a triangle: a validator that certifies it answers for
            // all of them at once (the same reach as point by point).
            const HullValidator *hulls = hullValidatorOf(*si);
            const bool piecesPass = piecesOfPassedMotionsPass(hulls);
            const PooledState fanFirst(pool);
            const PooledState fanLast(pool);
            auto fanFree = [&](std::size_t first, std::size_t last) {
                dense.state(first, fanFirst.get());
                dense.state(last, fanLast.get());
                const std::array<const ompl::base::State *, 3> fan{anchorState, fanFirst.get(), fanLast.get()};
                return countedCheckHull(*hulls, fan.data(), fan.size());
            };
            std::size_t anchor = 0;
            // The dense points up to this one are free motions from the anchor.
            std::size_t knownFree = 0;
            std::size_t replayedStates = 1;
            if (earlier && earlier->commonStates > 0)
            {
                const std::size_t common = dense.vertexPoint(earlier->commonStates - 1);
                for (const auto &a : earlier->trace.anchors)
                {
                    if (a.blocked > common)
                    {
                        // This anchor's reach went past the common points,
                        // all of them free from it.
                        anchor = a.dense;
                        knownFree = common;
                        break;
                    }
                    anchor = a.blocked - 1;
                    replayedStates = a.resultStates;
                    trace.anchors.push_back(a);
                }
            }
            for (std::size_t k = 0; k < replayedStates; ++k)
                out.appendRead(result,
                               earlier ? earlier->result.getState(static_cast<unsigned int>(k)) : path.getState(0));
            dense.state(anchor, anchorState);
            // A motion check can be as cheap as the question to ptc.
            PeriodicCheck stop(ptc, 16);
            bool complete = true;
            std::size_t vertex = 0;
            while (complete && anchor + 1 < m)
            {
                if (later)
                {
                    while (dense.vertexPoint(vertex + 1) <= anchor)
                        ++vertex;
                    const std::size_t offset = anchor - dense.vertexPoint(vertex);
                    const auto *found = later->places.find(
                        later->nodes[vertex], [&](const AnchorPlace &place) { return place.offset == offset; });
                    if (found)
                    {
                        continueAsEarlier(*later, found->entry, anchor, result, trace, out);
                        break;
                    }
                }
                std::size_t reach = std::max(anchor, knownFree);
                knownFree = 0;
                // The motions from the anchor to the points of its own
                // segment are pieces of a motion that passed: an exact check
                // passes them, unasked (a third of the fans on the poles and
                // the building, each certified).
                if (piecesPass)
                    reach = std::max(reach, dense.vertexPoint(dense.vertexAt(anchor) + 1));
                // Past a fan that was not certified, its points go one by one.
                std::size_t pointwiseTo = 0;
                while (reach + 1 < m && !stop.fired())
                {
                    if (hulls != nullptr && reach >= pointwiseTo)
                    {
                        const std::size_t end = dense.vertexPoint(dense.vertexAt(reach) + 1);
                        if (end >= reach + minFanPoints)
                        {
                            if (fanFree(reach, end))
                            {
                                reach = end;
                                continue;
                            }
                            // Halve the refused fan while its first part is
                            // certified: with the discrete check a certificate
                            // costs less than the motions it stands for (the
                            // building 51.9 -> 47.2 ms); with the exact check
                            // it costs 1-3 % (docs/benchmarks.md, "Session 13").
                            reach = *halveRefused(reach, end, minFanPoints, [&](std::size_t from, std::size_t to) {
                                return std::optional<bool>(fanFree(from, to));
                            });
                            pointwiseTo = end;
                            continue;
                        }
                    }
                    dense.state(reach + 1, next);
                    if (!countedCheckMotion(*si, anchorState, next))
                        break;
                    ++reach;
                }
                // The dense points past the anchor were never checked: an
                // interrupted pass keeps the path it was given. Nothing
                // reachable happens only where a discrete motion validator
                // passed a motion that it rejects piecewise; the pass then
                // keeps the path it was given too.
                complete = !stop.fired() && reach > anchor;
                if (complete)
                {
                    // Reaching only a repeated vertex of the path moves the
                    // anchor but adds no zero-length motion.
                    dense.state(reach, next);
                    if (distance(anchorState, next) > 0)
                        out.appendMade(result, next);
                    trace.anchors.push_back({anchor, reach + 1, result.getStateCount()});
                    std::swap(anchorState, next);
                    anchor = reach;
                }
            }
            trace.finished = complete;
            if (!complete)
                out.assign(result, path);
        }

        ompl::geometric::PathGeometric pull(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                            const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool)
        {
            PullTrace unused;
            ResultStates out(pool, nullptr);
            ompl::geometric::PathGeometric result(path.getSpaceInformation());
            pull(path, DensePoints(path, uvdResolution), ptc, pool, out, std::nullopt, unused, nullptr, result);
            return result;
        }

        /// The result's states after each corner: a path that begins with
        /// this one's first c states gets the same cuts at corners 1..c-2
        /// (a corner's cut reads the state kept before it, the corner and the
        /// next state).
        struct CutTrace
        {
            /// After the start and after each corner, inline for a cut's usual few.
            boost::container::small_vector<std::size_t, 16> resultStates;
            bool finished{false};
        };

        using EarlierCut = EarlierPrefix<CutTrace>;

        /// The earlier cuts' corners by the suffix-tree node of the corner:
        /// a corner with the same state kept before it and the same path
        /// after it is cut as the earlier one was, and so are all after it.
        using CornerPlaces = FiledByNode<TraceEntry>;
        using EarlierCorners = EarlierSuffixes<CutTrace, CornerPlaces>;

        /// The earlier corner at \p corner's place with \p previous kept before it, if any.
        std::optional<TraceEntry> findCorner(const EarlierCorners &earlier, std::size_t corner,
                                             const ompl::base::State *previous, const ompl::base::SpaceInformation &si)
        {
            const StateEquality equal(si);
            const auto *found = earlier.places.find(earlier.nodes[corner], [&](const TraceEntry &c) {
                const auto &kept = earlier.traces[c.path]->resultStates[c.entry - 1];
                return equal(earlier.results[c.path].getState(static_cast<unsigned int>(kept - 1)), previous);
            });
            if (!found)
                return std::nullopt;
            return *found;
        }

        /// Appends to \p result and \p trace what the earlier cut did from its corner \p from on.
        void cutAsEarlier(const EarlierCorners &earlier, const TraceEntry &from, ompl::geometric::PathGeometric &result,
                          CutTrace &trace, StatePool &pool)
        {
            const auto &states = earlier.traces[from.path]->resultStates;
            const auto &done = earlier.results[from.path];
            const std::size_t kept = states[from.entry - 1];
            const std::size_t have = result.getStateCount();
            for (std::size_t k = kept; k < done.getStateCount(); ++k)
                pool.append(result, done.getState(static_cast<unsigned int>(k)));
            for (std::size_t c = from.entry; c < states.size(); ++c)
                trace.resultStates.push_back(states[c] - kept + have);
        }

        ompl::geometric::PathGeometric cut(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                           const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool,
                                           const std::optional<EarlierCut> &earlier, CutTrace &trace,
                                           const EarlierCorners *later = nullptr)
        {
            const auto &si = path.getSpaceInformation();
            const StateDistance distance(*si);
            const std::size_t n = path.getStateCount();
            // One named result on every return, so that it is not copied
            // (PathGeometric has no move constructor).
            ompl::geometric::PathGeometric result(si);
            if (n < 3)
            {
                pool.assign(result, path);
                return result;
            }
            const auto &space = si->getStateSpace();
            // Each corner becomes at most two states.
            result.getStates().reserve(2 * n);
            // Corners 1..first-1 are the earlier path's.
            std::size_t first = 1;
            if (earlier && earlier->commonStates >= 3)
                first = std::min(earlier->commonStates - 1, n - 1);
            trace.resultStates.push_back(1);
            if (first > 1)
            {
                const auto &copied = earlier->trace.resultStates;
                for (std::size_t k = 0; k < copied[first - 1]; ++k)
                    pool.append(result, earlier->result.getState(static_cast<unsigned int>(k)));
                trace.resultStates.insert(trace.resultStates.end(), copied.begin() + 1,
                                          copied.begin() + static_cast<std::ptrdiff_t>(first));
            }
            else
                pool.append(result, path.getState(0));
            const std::array<PooledState, 4> chordEnds{PooledState(pool), PooledState(pool), PooledState(pool),
                                                       PooledState(pool)};
            ompl::base::State *a = chordEnds[0].get();
            ompl::base::State *b = chordEnds[1].get();
            ompl::base::State *freeA = chordEnds[2].get();
            ompl::base::State *freeB = chordEnds[3].get();
            const HullValidator *hulls = hullValidatorOf(*si);
            const bool piecesPass = piecesOfPassedMotionsPass(hulls);
            PeriodicCheck stop(ptc, 16);
            bool continued = false;
            for (std::size_t i = first; i + 1 < n && !stop.fired(); ++i)
            {
                // The corner's first neighbour is the last state kept: the last
                // chord's far end once a corner is cut.
                const ompl::base::State *previous =
                    result.getState(static_cast<unsigned int>(result.getStateCount() - 1));
                if (later)
                    if (const auto from = findCorner(*later, i, previous, *si))
                    {
                        cutAsEarlier(*later, *from, result, trace, pool);
                        continued = true;
                        break;
                    }
                const ompl::base::State *corner = path.getState(i);
                const ompl::base::State *next = path.getState(i + 1);
                trace.resultStates.push_back(result.getStateCount());
                // A vertex within Delta d of the last one kept splits a corner in
                // two, each with a segment too short to cut along: it is dropped
                // when the motion past it is free (a triangle narrower than
                // Delta d, which the sweeps ignore anyway).
                if (distance(previous, corner) < uvdResolution && countedCheckMotion(*si, previous, next))
                    continue;
                const double longer = std::max(distance(previous, corner), distance(corner, next));
                const double step = longer > uvdResolution ? uvdResolution / longer : 1.0;
                // The chord's ends stop at the segments' midpoints: a corner cut
                // further would leave the next one a segment too short to cut
                // along (removing a corner outright is the pull's work).
                double cut = 0;
                while (cut + step <= 0.5 && !stop.fired())
                {
                    space->interpolate(corner, previous, cut + step, a);
                    space->interpolate(corner, next, cut + step, b);
                    if (!countedCheckMotion(*si, a, b))
                        break;
                    std::swap(a, freeA);
                    std::swap(b, freeB);
                    cut += step;
                    // Past the first free chord, the sweep's chords up to the
                    // midpoints lie in the hull of that chord and the last:
                    // certified, the corner is cut as deep at once.
                    if (hulls != nullptr && cut == step)
                    {
                        double deepest = cut;
                        while (deepest + step <= 0.5)
                            deepest += step;
                        if (deepest >= cut + static_cast<double>(minFanPoints) * step)
                        {
                            space->interpolate(corner, previous, deepest, a);
                            space->interpolate(corner, next, deepest, b);
                            const std::array<const ompl::base::State *, 4> band{freeA, freeB, a, b};
                            if (countedCheckHull(*hulls, band.data(), band.size()))
                            {
                                std::swap(a, freeA);
                                std::swap(b, freeB);
                                cut = deepest;
                                break;
                            }
                        }
                    }
                }
                // The motions to the cut's ends are pieces of the corner's two
                // segments, motions that passed. A discrete validator checks
                // other points of a piece, so it is asked; an exact one
                // passes every piece (on the building these checks were a
                // sixth of the filtering's and none failed).
                if (cut > 0 &&
                    (piecesPass || (countedCheckMotion(*si, previous, freeA) && countedCheckMotion(*si, freeB, next))))
                {
                    pool.append(result, freeA);
                    pool.append(result, freeB);
                }
                else
                    pool.append(result, corner);
                trace.resultStates.back() = result.getStateCount();
            }
            if (!continued)
                pool.append(result, path.getState(n - 1));
            trace.finished = !stop.fired();
            if (!trace.finished)
                pool.assign(result, path);
            return result;
        }
    } // namespace

    ompl::geometric::PathGeometric shortenPath(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                               const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool)
    {
        ompl::geometric::PathGeometric backward(path.getSpaceInformation());
        pool.assign(backward, path);
        backward.reverse();
        auto shortened = pull(backward, uvdResolution, ptc, pool);
        pool.give(backward);
        shortened.reverse();
        auto result = pull(shortened, uvdResolution, ptc, pool);
        pool.give(shortened);
        return result;
    }

    void pullEachSharing(const std::vector<ompl::geometric::PathGeometric> &paths, double uvdResolution,
                         const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool, SharedStatePaths &results)
    {
        ResultStates out(pool, &results);
        // The points of the path pulled last: eachSharingWork() records a
        // pull's anchors right after the pull, by the same points (on the
        // poles a second reckoning of them was 0.8 % of a solve).
        std::optional<DensePoints> dense;
        eachSharingWork<PullTrace, AnchorPlaces>(
            paths, ptc,
            [&](const auto &path, const auto &earlier, PullTrace &trace, const EarlierAnchors &later,
                ompl::geometric::PathGeometric &result) {
                dense.emplace(path, uvdResolution);
                pull(path, *dense, ptc, pool, out, earlier, trace, &later, result);
            },
            [&](const auto &, std::size_t id, const auto &nodes, const PullTrace &trace, AnchorPlaces &places) {
                // The first pull to set an anchor at a place keeps it.
                for (std::size_t e = 0; e < trace.anchors.size(); ++e)
                {
                    const std::size_t at = trace.anchors[e].dense;
                    const std::size_t vertex = dense->vertexAt(at);
                    const std::size_t offset = at - dense->vertexPoint(vertex);
                    if (!places.find(nodes[vertex], [&](const AnchorPlace &place) { return place.offset == offset; }))
                        places.file(nodes[vertex], AnchorPlace{offset, TraceEntry{id, e}});
                }
            },
            results.paths());
    }

    ompl::geometric::PathGeometric cutCorners(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                              const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool)
    {
        CutTrace unused;
        return cut(path, uvdResolution, ptc, pool, std::nullopt, unused);
    }

    double cutCornersLowerBound(const ompl::geometric::PathGeometric &path, double uvdResolution)
    {
        const std::size_t n = path.getStateCount();
        if (n < 3)
            return pathLength(path);
        const auto &si = *path.getSpaceInformation();
        const StateDistance distance(si);
        std::vector<double> lengths(n - 1);
        for (std::size_t i = 0; i + 1 < n; ++i)
            lengths[i] =
                distance(path.getState(static_cast<unsigned int>(i)), path.getState(static_cast<unsigned int>(i + 1)));
        // Corner j is kept or cut, never dropped, when the state kept before
        // it is at least uvdResolution away: the segment before it is at
        // least twice as long (the state kept lies on its first half, or
        // within uvdResolution of its first vertex when that was dropped).
        // The margin covers the rounding of the cut's fractions.
        const double keptPast = 2.0 * uvdResolution * (1.0 + 1e-6);
        auto neverDropped = [&](std::size_t j) { return j == 0 || j == n - 1 || lengths[j - 1] >= keptPast; };
        ompl::base::State *last = si.cloneState(path.getState(0));
        ompl::base::State *midpoint = si.allocState();
        double bound = 0.0;
        for (std::size_t i = 0; i + 1 < n; ++i)
        {
            if (!neverDropped(i) || !neverDropped(i + 1))
                continue;
            si.getStateSpace()->interpolate(path.getState(static_cast<unsigned int>(i)),
                                            path.getState(static_cast<unsigned int>(i + 1)), 0.5, midpoint);
            bound += distance(last, midpoint);
            std::swap(last, midpoint);
        }
        bound += distance(last, path.getState(static_cast<unsigned int>(n - 1)));
        si.freeState(last);
        si.freeState(midpoint);
        return bound;
    }

    std::vector<ompl::geometric::PathGeometric> cutCornersEach(const std::vector<ompl::geometric::PathGeometric> &paths,
                                                               double uvdResolution,
                                                               const ompl::base::PlannerTerminationCondition &ptc,
                                                               StatePool &pool)
    {
        std::vector<ompl::geometric::PathGeometric> results;
        eachSharingWork<CutTrace, CornerPlaces>(
            paths, ptc,
            [&](const auto &path, const auto &earlier, CutTrace &trace, const EarlierCorners &later,
                ompl::geometric::PathGeometric &result) {
                auto corners = cut(path, uvdResolution, ptc, pool, earlier, trace, &later);
                swapStates(result, corners);
            },
            [](const auto &path, std::size_t id, const auto &nodes, const CutTrace &, CornerPlaces &places) {
                for (std::size_t corner = 1; corner + 1 < path.getStateCount(); ++corner)
                    places.file(nodes[corner], TraceEntry{id, corner});
            },
            results);
        return results;
    }

    ompl::geometric::PathGeometric tightenPath(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                               const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool)
    {
        // The pull's own vertices lie on the path it was given, in free
        // space where a tangent to an obstacle left it: cut them too.
        auto cut = cutCorners(path, uvdResolution, ptc, pool);
        auto shortened = shortenPath(cut, uvdResolution, ptc, pool);
        pool.give(cut);
        auto result = cutCorners(shortened, uvdResolution, ptc, pool);
        pool.give(shortened);
        return result;
    }
} // namespace ctopprm
