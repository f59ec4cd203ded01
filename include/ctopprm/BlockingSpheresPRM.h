#pragma once

/// \file
/// The blocking-spheres planner, one of the paper's comparison methods.

#include <ctopprm/MultiPathPlanner.h>

#include <memory>

namespace ctopprm
{
    /// Settings of BlockingSpheresPRM; defaults follow the CTopPRM authors'
    /// re-implementation on the windows maps.
    struct BlockingSpheresSettings
    {
        /// Roadmap vertices, start and goal included. Range [3, 10^7].
        unsigned int samples{500};
        /// Nearest neighbours each sample tries to connect to. Range [1, 1000].
        unsigned int neighbours{13};
        /// Informed ellipsoid's major axis over the start-goal distance. Range [1.01, 1000].
        double ellipseRatio{3.0};
        /// Dijkstra-and-block rounds. Range [1, 10^4].
        unsigned int maxPaths{30};
        /// 1: the one-level splice recursion after the rounds; 0: none. Range [0, 1].
        unsigned int splice{1};
        /// Prune paths longer than this times the shortest. Range [1, 100].
        double kappaS{1.5};
        /// Delta d of the UVD check and shortening, metres; 0 derives it. Range [0, 10^6].
        double uvdResolution{0.0};
        /// Rejection-sampling draws per wanted vertex. Range [1, 10^6].
        unsigned int samplingAttempts{100};
        /// Seed; 0 draws one. Range [0, 2^32 - 1].
        unsigned int seed{0};

        template <typename Visitor> static void forEachField(Visitor &&visit)
        {
            using S = BlockingSpheresSettings;
            visit(SettingField<S, unsigned int>{"samples", &S::samples, 3, 1e7, "50:50:10000",
                                                "roadmap vertices, start and goal included"});
            visit(SettingField<S, unsigned int>{"neighbours", &S::neighbours, 1, 1000, "1:1:50",
                                                "nearest neighbours each sample tries to connect to"});
            visit(SettingField<S, double>{"ellipse_ratio", &S::ellipseRatio, 1.01, 1000, "1.05:0.05:10.",
                                          "informed ellipsoid's major axis over the start-goal distance"});
            visit(SettingField<S, unsigned int>{"max_paths", &S::maxPaths, 1, 1e4, "1:1:100",
                                                "Dijkstra-and-block rounds"});
            visit(SettingField<S, unsigned int>{"splice", &S::splice, 0, 1, "0:1:1",
                                                "1: splice around each blocked vertex once"});
            visit(SettingField<S, double>{"kappa_s", &S::kappaS, 1, 100, "1.:0.05:5.",
                                          "prune paths longer than this times the shortest"});
            visit(SettingField<S, double>{"uvd_resolution", &S::uvdResolution, 0, 1e6, "0.:0.01:1.",
                                          "Delta d of the UVD check and shortening; 0 derives it"});
            visit(SettingField<S, unsigned int>{"sampling_attempts", &S::samplingAttempts, 1, 1e6, "1:1:1000",
                                                "rejection-sampling draws per wanted vertex"});
            visit(SettingField<S, unsigned int>{"seed", &S::seed, 0, 4294967295.0, "0:1:1000",
                                                "seed of the planner's random numbers; 0 draws one"});
        }
    };

    /**
     * \brief "B. spheres": the blocking-spheres search of R. Penicka and
     * D. Scaramuzza, "Minimum-Time Quadrotor Waypoint Flight in Cluttered
     * Environments", IEEE RA-L 2022, as re-implemented for the comparison in
     * Novosad, Penicka and Vonasek, "CTopPRM", IEEE RA-L 2023.
     *
     * A dense k-nearest roadmap from the informed ellipsoid; then, up to
     * `max_paths` times, the shortest path, whose interior vertex of least
     * clearance (the validity checker's clearance()) gets a blocking sphere
     * of that clearance: every roadmap vertex inside it is removed. Once no
     * path is left, each path is spliced around its blocked vertex once (the
     * one-level recursion). The paths then go through CTopPRM's filtering
     * pipeline. With a validity checker that computes no clearance (0) the
     * sphere blocks only the vertex itself.
     */
    class BlockingSpheresPRM : public MultiPathPlanner
    {
    public:
        explicit BlockingSpheresPRM(const ompl::base::SpaceInformationPtr &si);
        ~BlockingSpheresPRM() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /// The roadmap; vertex tag 1 where a blocking sphere removed the vertex.
        void getPlannerData(ompl::base::PlannerData &data) const override;

        const BlockingSpheresSettings &settings() const { return settings_; }
        /// Throws std::invalid_argument when a setting is out of range.
        void setSettings(const BlockingSpheresSettings &settings);

    private:
        struct Run;
        void releaseRun() override;

        BlockingSpheresSettings settings_;
        std::unique_ptr<Run> run_;
    };
} // namespace ctopprm
