#pragma once

/// \file
/// The path deformation roadmap, one of the paper's comparison methods.

#include <ctopprm/comparison/VisibilityRoadmapPlanner.h>

namespace ctopprm
{
    /**
     * \brief "P-D-PRM": the path deformation roadmap of L. Jaillet and
     * T. Simeon, "Path Deformation Roadmaps: Compact Graphs with Useful
     * Cycles for Motion Planning", IJRR 2008, as re-implemented for the
     * comparison in Novosad, Penicka and Vonasek, "CTopPRM", IEEE RA-L 2023.
     *
     * Phase 1 builds a visibility PRM (Simeon et al. 2000) from half of the
     * samples, and N/8 more at a time until start and goal are connected.
     * Phase 2 offers the remaining samples: a sample that sees guards gi and
     * gj is added as their connector when gi-q-gj is not UVD-deformable into
     * a path gi-c-gj through a connector c they already share (a useful
     * cycle). The roadmap is searched for every simple start-goal path and the
     * paths go through CTopPRM's filtering pipeline. UVD stands in for the
     * original's visibility deformation, as in the authors' version.
     */
    class PathDeformationPRM : public VisibilityRoadmapPlanner
    {
    public:
        explicit PathDeformationPRM(const ompl::base::SpaceInformationPtr &si);

    protected:
        bool growGraph(VisibilityGraph &graph, const SolveContext &context) override;
    };
} // namespace ctopprm
