#pragma once

/// \file
/// Clustering Topological PRM as an OMPL planner.

#include <ctopprm/CTopPRMSettings.h>
#include <ctopprm/MultiPathPlanner.h>

#include <memory>

namespace ctopprm
{
    /**
     * \brief Clustering Topological PRM: several topologically distinct paths
     * between a start and a goal.
     *
     * M. Novosad, R. Penicka and V. Vonasek, "CTopPRM: Clustering Topological
     * PRM for Planning Multiple Distinct Paths in 3D Environments",
     * IEEE Robotics and Automation Letters, 2023.
     *
     * The pipeline: a dense roadmap from informed sampling (an ellipsoid with
     * foci at start and goal when the objective is path length and the space
     * is R^n, uniform otherwise), with a share of bridge-test samples in
     * narrow passages (`bridge_share`); clustering by a multi-source Dijkstra from
     * the start and the goal; new centroids where the shortest and the longest
     * connection between two clusters are not uniform-visibility-deformable
     * (UVD) into each other; a sparse graph of the clusters; a length-bounded
     * search for candidate paths (best first where the paper's is depth first,
     * and also through one cluster twice: `cluster_revisits`); shortening,
     * pruning by length and UVD filtering. docs/algorithm.md lists each
     * departure from the paper with the measurement behind it.
     *
     * Only OMPL's abstractions are used: the space's distance and
     * interpolation, the validity checker, and si->checkMotion for every
     * roadmap edge and every segment of the UVD check, so a custom motion
     * validator is honoured. A motion validator that is also a HullValidator
     * is asked for whole fans of the shortening's motions at once (the same
     * paths, fewer checks).
     *
     * Every distinct path is added to the ProblemDefinition as an exact
     * solution, shortest first (MultiPathPlanner). When the termination
     * condition fires the paths finished so far are returned; if none is, the
     * roadmap's shortest path, if there is one. The roadmap grows by
     * `samples` vertices at a time until start and goal are connected or the
     * termination condition fires. Runs with a non-zero `seed` repeat bit for
     * bit.
     */
    class CTopPRM : public PlannerWithSettings<CTopPRMSettings>
    {
    public:
        explicit CTopPRM(const ompl::base::SpaceInformationPtr &si);
        ~CTopPRM() override;

        /// The roadmap (vertex tag = cluster id, -1 where unreached), the
        /// centroids and the cluster graph (PlannerDataProperties.h).
        void getPlannerData(ompl::base::PlannerData &data) const override;

    protected:
        bool buildRoadmap(const SolveContext &context) override;
        void prepareSearch(const SolveContext &context) override;
        RawPaths findRawPaths(const SolveContext &context) override;
        std::optional<ompl::geometric::PathGeometric> roadmapPath() const override;
        void releaseRun() override;
        unsigned int passLimit() const override;
        bool growRoadmap(const SolveContext &context) override;

    private:
        struct Run;
        std::unique_ptr<Run> run_;
    };
} // namespace ctopprm
