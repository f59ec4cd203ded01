#pragma once

/// \file
/// The topological PRM of RAPTOR, one of the paper's comparison methods.

#include <ctopprm/comparison/VisibilityRoadmapPlanner.h>

namespace ctopprm
{
    /**
     * \brief "RAPTOR": the topological PRM of Zhou et al., "RAPTOR: Robust and
     * Perception-Aware Trajectory Replanning for Quadrotor Fast Flight", IEEE
     * T-RO 2021, as re-implemented for the comparison in Novosad, Penicka and
     * Vonasek, "CTopPRM", IEEE RA-L 2023.
     *
     * A sample that sees no guard becomes a guard; one that sees exactly two
     * guards g1, g2 becomes a connector of theirs, unless a connector c they
     * share already gives a UVD-equivalent path g1-c-g2, in which case the
     * shorter of the two is kept; other samples are dropped. The guard -
     * connector graph is searched for every simple start-goal path, and the
     * paths go through the filtering pipeline CTopPRM uses. Samples come from
     * the informed ellipsoid (the authors' version; the original drew in a box
     * around the start-goal segment) and the roadmap grows by `samples` more
     * until start and goal are connected.
     */
    class RaptorTopoPRM : public VisibilityRoadmapPlanner
    {
    public:
        explicit RaptorTopoPRM(const ompl::base::SpaceInformationPtr &si);

    protected:
        bool growGraph(VisibilityGraph &graph, const SolveContext &context) override;
    };
} // namespace ctopprm
