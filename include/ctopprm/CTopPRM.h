#pragma once

/// \file
/// Clustering Topological PRM as an OMPL planner.

#include <ctopprm/CTopPRMSettings.h>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <atomic>
#include <memory>
#include <vector>

namespace ctopprm
{
    /// Figures of the last solve; also published as OMPL progress properties
    /// (times in milliseconds).
    struct CTopPRMStatistics
    {
        std::size_t roadmapVertices{0};
        std::size_t roadmapEdges{0};
        std::size_t clusters{0};
        std::size_t uvdChecks{0}; ///< UVD checks of cluster connections
        std::size_t rawPaths{0};  ///< paths the cluster-graph search found
        std::size_t distinctPaths{0};
        double roadmapMs{0.0};
        double clusteringMs{0.0};
        double pathSearchMs{0.0};
        double filteringMs{0.0};
    };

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
     * is R^n, uniform otherwise); clustering by a multi-source Dijkstra from
     * the start and the goal; new centroids where the shortest and the longest
     * connection between two clusters are not uniform-visibility-deformable
     * (UVD) into each other; a sparse graph of the clusters; a depth-limited
     * depth-first search for candidate paths; shortening, pruning by length
     * and UVD filtering.
     *
     * Only OMPL's abstractions are used: the space's distance and
     * interpolation, the validity checker, and si->checkMotion for every
     * roadmap edge and every segment of the UVD check, so a custom motion
     * validator is honoured.
     *
     * Every distinct path is added to the ProblemDefinition as an exact
     * solution, shortest first. When the termination condition fires the
     * paths finished so far are returned; if none is, the roadmap's shortest
     * path, if there is one. The roadmap grows by `samples` vertices at a
     * time until start and goal are connected or the termination condition
     * fires. Runs with a non-zero `seed` repeat bit for bit.
     */
    class CTopPRM : public ompl::base::Planner
    {
    public:
        explicit CTopPRM(const ompl::base::SpaceInformationPtr &si);
        ~CTopPRM() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void setup() override;
        void clear() override;
        void clearQuery() override;
        /// The roadmap (vertex tag = cluster id, -1 where unreached), the
        /// centroids and the cluster graph (PlannerDataProperties.h).
        void getPlannerData(ompl::base::PlannerData &data) const override;

        const CTopPRMSettings &settings() const { return settings_; }
        /// Replaces every setting; throws std::invalid_argument when one is out of range.
        void setSettings(const CTopPRMSettings &settings);

        /// The UVD and shortening resolution in use: uvd_resolution, or the
        /// space's validity-checking resolution when that is 0. Set by setup().
        double resolution() const { return resolution_; }

        /// The distinct paths of the last solve, shortest first.
        const std::vector<ompl::geometric::PathGeometric> &distinctPaths() const { return paths_; }

        CTopPRMStatistics statistics() const;

    private:
        struct Run;

        void publish(const CTopPRMStatistics &statistics);
        void release();
        bool acquireQuery(const ompl::base::PlannerTerminationCondition &ptc, ompl::base::PlannerStatus &failure);

        CTopPRMSettings settings_;
        double resolution_{0.0};
        ompl::base::State *start_{nullptr};
        ompl::base::State *goal_{nullptr};
        std::unique_ptr<Run> run_;
        std::vector<ompl::geometric::PathGeometric> paths_;

        // Read by the Benchmark's progress thread while solve() runs.
        std::atomic<std::size_t> roadmapVertices_{0}, roadmapEdges_{0}, clusters_{0}, uvdChecks_{0}, rawPaths_{0},
            distinctPaths_{0};
        std::atomic<double> roadmapMs_{0.0}, clusteringMs_{0.0}, pathSearchMs_{0.0}, filteringMs_{0.0};
    };
} // namespace ctopprm
