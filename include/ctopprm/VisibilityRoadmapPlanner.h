#pragma once

/// \file
/// The part two of the paper's comparison methods share: a guard-connector
/// visibility roadmap searched for every simple path.

#include <ctopprm/MultiPathPlanner.h>

#include <memory>

namespace ctopprm
{
    class SeededSampler;
    class VisibilityGraph;

    /// Settings of the visibility-roadmap planners (RaptorTopoPRM,
    /// PathDeformationPRM); defaults follow the CTopPRM authors'
    /// re-implementations on the windows maps.
    struct VisibilityPRMSettings
    {
        /// Samples drawn (start and goal included). Range [3, 10^7].
        unsigned int samples{500};
        /// Informed ellipsoid's major axis over the start-goal distance. Range [1.01, 1000].
        double ellipseRatio{3.0};
        /// The search keeps at most this many raw paths (RAPTOR's original: 300). Range [1, 10^6].
        unsigned int maxRawPaths{2000};
        /// Prune paths longer than this times the shortest. Range [1, 100].
        double kappaS{1.5};
        /// Delta d of the UVD check and shortening, metres; 0 derives it. Range [0, 10^6].
        double uvdResolution{0.0};
        /// Rejection-sampling draws per wanted sample. Range [1, 10^6].
        unsigned int samplingAttempts{100};
        /// Seed; 0 draws one. Range [0, 2^32 - 1].
        unsigned int seed{0};

        template <typename Visitor> static void forEachField(Visitor &&visit)
        {
            using S = VisibilityPRMSettings;
            visit(SettingField<S, unsigned int>{"samples", &S::samples, 3, 1e7, "50:50:10000", "samples drawn"});
            visit(SettingField<S, double>{"ellipse_ratio", &S::ellipseRatio, 1.01, 1000, "1.05:0.05:10.",
                                          "informed ellipsoid's major axis over the start-goal distance"});
            visit(SettingField<S, unsigned int>{"max_raw_paths", &S::maxRawPaths, 1, 1e6, "10:10:100000",
                                                "the search keeps at most this many raw paths"});
            visit(SettingField<S, double>{"kappa_s", &S::kappaS, 1, 100, "1.:0.05:5.",
                                          "prune paths longer than this times the shortest"});
            visit(SettingField<S, double>{"uvd_resolution", &S::uvdResolution, 0, 1e6, "0.:0.01:1.",
                                          "Delta d of the UVD check and shortening; 0 derives it"});
            visit(SettingField<S, unsigned int>{"sampling_attempts", &S::samplingAttempts, 1, 1e6, "1:1:1000",
                                                "rejection-sampling draws per wanted sample"});
            visit(SettingField<S, unsigned int>{"seed", &S::seed, 0, 4294967295.0, "0:1:1000",
                                                "seed of the planner's random numbers; 0 draws one"});
        }
    };

    /// A multi-path planner whose roadmap is a visibility graph of guards and
    /// connectors (vertex 0 the start, 1 the goal). solve() builds it with the
    /// derived planner's rule, searches it for every simple start-goal path and
    /// runs CTopPRM's filtering pipeline.
    class VisibilityRoadmapPlanner : public MultiPathPlanner
    {
    public:
        ~VisibilityRoadmapPlanner() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /// Guards (tag 1), connectors (tag 0) and their edges.
        void getPlannerData(ompl::base::PlannerData &data) const override;

        const VisibilityPRMSettings &settings() const { return settings_; }
        /// Throws std::invalid_argument when a setting is out of range.
        void setSettings(const VisibilityPRMSettings &settings);

    protected:
        VisibilityRoadmapPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name);

        /// Adds samples to \p graph by the planner's rule; true once start and goal are connected.
        virtual bool buildRoadmap(VisibilityGraph &graph, SeededSampler &sampler, double resolution,
                                  const ompl::base::PlannerTerminationCondition &ptc) = 0;

        VisibilityPRMSettings settings_;

    private:
        void releaseRun() override;

        std::unique_ptr<VisibilityGraph> graph_;
    };
} // namespace ctopprm
