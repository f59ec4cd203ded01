#pragma once

#include "comparison/VisibilityGraph.h"

#include <ctopprm/PlannerStatistics.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <functional>
#include <optional>

namespace ctopprm
{
    /// What a visibility rule did with a sample.
    enum class Insertion
    {
        Guard,     ///< it saw no guard (or no component) and became one
        Connector, ///< it joined guards
        Replaced,  ///< it took the place of an equivalent, longer connector
        Dropped
    };

    /// RAPTOR's rule (Zhou et al. 2021): no guard seen -> guard; exactly two,
    /// g1 and g2 -> a connector of theirs, unless a connector c they share
    /// gives a path g1-c-g2 UVD-equivalent to g1-q-g2: then q replaces c when
    /// shorter and is dropped otherwise; one, or three or more -> dropped.
    /// Its UVD checks are counted in \p statistics; a sample whose check \p ptc
    /// cut short is dropped.
    Insertion insertRaptorSample(VisibilityGraph &graph, const ompl::base::State *q, double uvdResolution,
                                 const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &statistics);

    /// Phase 1 of the path deformation roadmap, the visibility PRM of Simeon
    /// et al. 2000: a sample that sees no connected component becomes a guard
    /// of a new one; one that sees guards of two or more components becomes a
    /// connector joined to one guard of each; one that sees a single component
    /// is dropped.
    Insertion insertVisibilitySample(VisibilityGraph &graph, const ompl::base::State *q);

    /// Phase 2 of the path deformation roadmap (Jaillet and Simeon 2008, as the
    /// CTopPRM authors implement it): q, seeing guards gi and gj, becomes their
    /// connector when the path gi-q-gj is not UVD-deformable into any path
    /// gi-c-gj through a connector c they share (a useful cycle). The first
    /// pair of guards that q sees and for which that holds is taken. Its UVD
    /// checks are counted in \p statistics; a sample whose check \p ptc cut
    /// short is dropped.
    Insertion insertUsefulCycleSample(VisibilityGraph &graph, const ompl::base::State *q, double uvdResolution,
                                      const ompl::base::PlannerTerminationCondition &ptc,
                                      PlannerStatistics &statistics);

    class SeededSampler;

    /// Feeds valid samples to \p insert: \p firstBatch of them, then
    /// \p nextBatch more at a time until the start and the goal guard are
    /// connected or \p ptc fires. Returns the number of samples used, or
    /// nothing when the two were never connected.
    std::optional<unsigned int> growUntilConnected(VisibilityGraph &graph, SeededSampler &sampler,
                                                   unsigned int firstBatch, unsigned int nextBatch,
                                                   unsigned int attempts,
                                                   const std::function<void(const ompl::base::State *)> &insert,
                                                   const ompl::base::PlannerTerminationCondition &ptc);
} // namespace ctopprm
