#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <vector>

namespace ctopprm
{
    class SharedStatePaths;
    class StatePool;

    /// Every function here takes the states of its results and scratch
    /// states from \p pool (of the paths' space) and gives back the scratch.
    /// Each expects every segment of a path it is given to be a motion that
    /// passed si->checkMotion, as every motion of its results does (or a
    /// piece of one): with a HullValidator that checks motions exactly, the
    /// pieces of such a motion are not asked again.

    /// Shortens a path while keeping it in its class: a backward then a
    /// forward pass over the path densified at \p uvdResolution; each pass keeps
    /// an anchor and moves on while the straight motion from the anchor to the
    /// next point is free (si->checkMotion), and makes the last point it could
    /// reach the new anchor. Every motion from the anchor to the points it
    /// passes was checked (or is a piece of the anchor's own segment, with an
    /// exact check), so the original is swept onto the result through free
    /// space. Every motion of the result passed si->checkMotion. The
    /// result is never longer than \p path. Where the motion validator is a
    /// HullValidator, the motions from the anchor to the points of one
    /// segment of the path are asked as one fan first; a certified fan
    /// stands for them, so the result is the same with fewer checks.
    ///
    /// Unlike the authors' code it needs no distance field and never adds a
    /// point whose motions were not checked. When \p ptc fires it returns the
    /// result of the last finished pass (\p path itself if none finished).
    ompl::geometric::PathGeometric shortenPath(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                               const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool);

    /// The forward pass of shortenPath() alone on each path (half the
    /// checks, for paths that are shortened again later), the results in the
    /// paths' order, appended to \p results (empty). A path that begins with
    /// some states of an earlier one gets the anchors the two share without
    /// checking them again, and an anchor at a point where an earlier pull
    /// had one, on a common suffix, goes on as that pull did: each result is
    /// the one the pass alone gives (on the poles and the building this left
    /// about an eighth of the pass's checks; src/pipeline/PassSharing.h).
    /// The results share their states: a state a result has in common with
    /// \p paths or with an earlier result is that path's state, not a copy,
    /// so \p paths must outlive \p results. Stops when \p ptc fires, with
    /// the results of the paths before.
    void pullEachSharing(const std::vector<ompl::geometric::PathGeometric> &paths, double uvdResolution,
                         const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool,
                         SharedStatePaths &results);

    /// Cuts each interior corner of \p path as deep as a free sweep allows:
    /// the chord joining the points at fraction s of the corner's two
    /// segments moves from the corner (s = 0) towards its neighbours, its
    /// ends at most \p uvdResolution a step, until checkMotion rejects one
    /// or s reaches 1/2; the corner becomes the two ends of the last free
    /// chord, if the motions to them from its neighbours pass too (pieces of
    /// the corner's segments, not asked of an exact check). The chords sweep
    /// the cut-off triangle, so the result keeps the class; a corner against
    /// an obstacle costs one motion check. Where the motion validator is a
    /// HullValidator, the chords past the first free one are asked as one
    /// band (the hull of that chord and the deepest), the same cut where it
    /// is certified. A vertex closer than \p uvdResolution to the last one
    /// kept is dropped when the motion past it is free.
    ///
    /// Why: shortenPath() stops at a corner in free space when neither of its
    /// neighbours sees past it (a path that enters a tunnel at one edge,
    /// leaves it near the other and turns back; windows-1s-3-1s's third class
    /// came out 1.5 m longer in some runs than in others). When \p ptc fires
    /// it returns \p path.
    ompl::geometric::PathGeometric cutCorners(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                              const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool);

    /// A length that no cutCorners(\p path, \p uvdResolution) is shorter
    /// than (where interpolate() follows a shortest path, as in real vector
    /// spaces): the polyline from the first state through the midpoints of
    /// the segments that the cut keeps to the last. A cut stops at the
    /// segments' midpoints, so the result keeps a piece of each segment
    /// around its midpoint, unless a vertex beside it may be dropped: only
    /// one within \p uvdResolution of the state kept before it, which takes
    /// a segment before it shorter than 2 x \p uvdResolution.
    ///
    /// Why: the first filtering round cuts the corners of the paths beyond
    /// its bound to see whether they come back under it; on the building
    /// this bound shows 85 % of them never will, without a check.
    double cutCornersLowerBound(const ompl::geometric::PathGeometric &path, double uvdResolution);

    /// cutCorners() on each path, sharing the cuts of common prefixes, and
    /// of common suffixes from a corner with the same state kept before it,
    /// as pullEachSharing() shares anchors.
    std::vector<ompl::geometric::PathGeometric> cutCornersEach(const std::vector<ompl::geometric::PathGeometric> &paths,
                                                               double uvdResolution,
                                                               const ompl::base::PlannerTerminationCondition &ptc,
                                                               StatePool &pool);

    /// cutCorners(), shortenPath(), cutCorners(): a path no longer than \p
    /// path, closer to the shortest of its class than shortenPath() alone
    /// gets.
    ompl::geometric::PathGeometric tightenPath(const ompl::geometric::PathGeometric &path, double uvdResolution,
                                               const ompl::base::PlannerTerminationCondition &ptc, StatePool &pool);
} // namespace ctopprm
