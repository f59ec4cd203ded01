#pragma once

/// \file
/// What ctopprm's multi-path planners share: the query, seeded sampling, the
/// filtering pipeline, the solutions and the statistics.

#include <ctopprm/Settings.h>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

namespace ctopprm
{
    class SeededSampler;

    /// Figures of the last solve; also published as OMPL progress properties
    /// (times in milliseconds). Fields a planner has no stage for stay 0.
    struct PlannerStatistics
    {
        std::size_t roadmapVertices{0};
        std::size_t roadmapEdges{0};
        std::size_t clusters{0};  ///< CTopPRM's clusters
        std::size_t uvdChecks{0}; ///< UVD checks while building the roadmap or clusters
        std::size_t rawPaths{0};  ///< paths the search found, before filtering
        std::size_t distinctPaths{0};
        double roadmapMs{0.0};
        double clusteringMs{0.0};
        double pathSearchMs{0.0};
        double filteringMs{0.0};
    };

    /**
     * \brief Base of the planners that return several topologically distinct
     * paths (CTopPRM and the paper's comparison methods).
     *
     * A solve reads one start and one goal (sampled from a
     * GoalSampleableRegion) from the ProblemDefinition, so a new query is
     * taken without clearQuery(). Every returned path goes into the
     * ProblemDefinition as an exact solution, shortest first.
     */
    class MultiPathPlanner : public ompl::base::Planner
    {
    public:
        MultiPathPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name);
        ~MultiPathPlanner() override;

        void clear() override;
        /// Everything these planners build belongs to one query, so this frees as much as clear().
        void clearQuery() override;

        /// The distinct paths of the last solve, shortest first.
        const std::vector<ompl::geometric::PathGeometric> &distinctPaths() const { return paths_; }

        PlannerStatistics statistics() const;

    protected:
        /// Registers each field of \p settings as an OMPL parameter with its
        /// range suggestion; an out-of-range value is refused with a warning.
        template <typename S> void declareSettings(S &settings)
        {
            S::forEachField([this, &settings](const auto &field) {
                using T = std::remove_reference_t<decltype(settings.*field.member)>;
                params().template declareParam<T>(
                    field.name,
                    [&settings, field](T value) {
                        checkSettingRange(field.name, static_cast<double>(value), field.min, field.max);
                        settings.*field.member = value;
                    },
                    [&settings, field]() { return settings.*field.member; });
                params()[field.name].setRangeSuggestion(field.rangeSuggestion);
            });
        }

        /// The first steps of every solve: checks the planner is set up, reads the
        /// start and the goal and resets the statistics; false with \p failure set
        /// when the start or the goal is missing or invalid.
        bool beginSolve(const ompl::base::PlannerTerminationCondition &ptc, ompl::base::PlannerStatus &failure);
        const ompl::base::State *start() const { return start_; }
        const ompl::base::State *goal() const { return goal_; }

        /// A sampler seeded with \p seed (0 draws one from OMPL's generator),
        /// informed by the ellipsoid of major axis ellipseRatio x |start - goal|
        /// when the objective is path length and the space is R^n.
        std::unique_ptr<SeededSampler> makeSampler(unsigned int seed, double ellipseRatio) const;

        /// \p uvdResolution, or the space's validity-checking resolution when it is 0.
        double resolveResolution(double uvdResolution) const;

        /// Runs the shared filtering pipeline on \p raw, adds the distinct
        /// paths to the ProblemDefinition and returns EXACT_SOLUTION. When
        /// nothing survives (the run was stopped, say), \p fallback is returned
        /// instead, shortened if there is time.
        ompl::base::PlannerStatus finish(std::vector<ompl::geometric::PathGeometric> raw, double kappaS,
                                         double resolution,
                                         const std::optional<ompl::geometric::PathGeometric> &fallback,
                                         const ompl::base::PlannerTerminationCondition &ptc, PlannerStatistics &stats);

        /// Makes \p stats what the progress properties report.
        void publish(const PlannerStatistics &stats);

        /// Frees what the derived planner built for the last query.
        virtual void releaseRun() = 0;

        /// Registers the progress properties of the statistics a planner has.
        void addStatisticsProperties(bool clusterStages);

    private:
        void release();

        ompl::base::State *start_{nullptr};
        ompl::base::State *goal_{nullptr};
        std::vector<ompl::geometric::PathGeometric> paths_;

        // Read by the Benchmark's progress thread while solve() runs.
        std::atomic<std::size_t> roadmapVertices_{0}, roadmapEdges_{0}, clusters_{0}, uvdChecks_{0}, rawPaths_{0},
            distinctPaths_{0};
        std::atomic<double> roadmapMs_{0.0}, clusteringMs_{0.0}, pathSearchMs_{0.0}, filteringMs_{0.0};
    };
} // namespace ctopprm
