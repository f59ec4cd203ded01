#pragma once

/// \file
/// Every setting of ctopprm::CTopPRM, its default, unit and valid range, in
/// one place: the planner's declareParam, the scene files, the command line
/// and the benchmarks all read them from here.

#include <ctopprm/Settings.h>

namespace ctopprm
{
    /// The settings of CTopPRM. Defaults are the paper's windows settings
    /// (Novosad, Penicka and Vonasek, RA-L 2023, Table I and the authors'
    /// configuration files).
    struct CTopPRMSettings
    {
        /// Roadmap vertices, start and goal included. Range [3, 10^7].
        unsigned int samples{500};
        /// Nearest neighbours each sample tries to connect to, itself not
        /// counted (the authors' k = 14 counts the sample itself). Range [1, 1000].
        unsigned int neighbours{13};
        /// M: the clustering stops at this many clusters. Range [2, 10^5].
        unsigned int maxClusters{9};
        /// Below this many clusters a centroid is added even when every pair of
        /// clusters is deformable. Range [2, 10^5], at most maxClusters.
        unsigned int minClusters{4};
        /// kappa_p: the path search drops a branch longer than kappa_p x the
        /// roadmap's shortest path. Range [1, 100].
        double kappaP{1.8};
        /// kappa_s: paths longer than kappa_s x the shortest are pruned. Range [1, 100].
        double kappaS{1.5};
        /// Informed sampling: the ellipsoid's major axis is this ratio times the
        /// start-goal distance. Range [1.01, 1000].
        double ellipseRatio{3.0};
        /// Delta d of the UVD check and of shortening, in the state space's
        /// distance units (metres). 0 derives it from the space's
        /// state-validity checking resolution. Range [0, 10^6].
        double uvdResolution{0.0};
        /// The path search stops after this many raw paths. Range [1, 10^6].
        unsigned int maxRawPaths{2000};
        /// Rejection sampling gives up after this many draws per wanted vertex
        /// (and then tries again while the termination condition allows).
        /// Range [1, 10^6].
        unsigned int samplingAttempts{100};
        /// Seed of the planner's own random numbers; 0 draws one from OMPL's
        /// global generator at each solve. Range [0, 2^32 - 1].
        unsigned int seed{0};

        /// Throws std::invalid_argument naming the first field out of range,
        /// or min_clusters above max_clusters.
        void validate() const;

        /// Calls \p visit with a SettingField for every setting, in a fixed order.
        template <typename Visitor> static void forEachField(Visitor &&visit)
        {
            using S = CTopPRMSettings;
            visit(SettingField<S, unsigned int>{"samples", &S::samples, 3, 1e7, "50:50:10000",
                                                "roadmap vertices, start and goal included"});
            visit(SettingField<S, unsigned int>{"neighbours", &S::neighbours, 1, 1000, "1:1:50",
                                                "nearest neighbours each sample tries to connect to"});
            visit(SettingField<S, unsigned int>{"max_clusters", &S::maxClusters, 2, 1e5, "2:1:100",
                                                "M, the most clusters"});
            visit(SettingField<S, unsigned int>{"min_clusters", &S::minClusters, 2, 1e5, "2:1:100",
                                                "clusters added even when all pairs are deformable"});
            visit(SettingField<S, double>{"kappa_p", &S::kappaP, 1, 100, "1.:0.1:5.",
                                          "path search length bound, times the shortest roadmap path"});
            visit(SettingField<S, double>{"kappa_s", &S::kappaS, 1, 100, "1.:0.05:5.",
                                          "prune paths longer than this times the shortest"});
            visit(SettingField<S, double>{"ellipse_ratio", &S::ellipseRatio, 1.01, 1000, "1.05:0.05:10.",
                                          "informed ellipsoid's major axis over the start-goal distance"});
            visit(SettingField<S, double>{"uvd_resolution", &S::uvdResolution, 0, 1e6, "0.:0.01:1.",
                                          "Delta d of the UVD check and shortening; 0 derives it"});
            visit(SettingField<S, unsigned int>{"max_raw_paths", &S::maxRawPaths, 1, 1e6, "10:10:100000",
                                                "path search stops after this many raw paths"});
            visit(SettingField<S, unsigned int>{"sampling_attempts", &S::samplingAttempts, 1, 1e6, "1:1:1000",
                                                "rejection-sampling draws per wanted vertex"});
            visit(SettingField<S, unsigned int>{"seed", &S::seed, 0, 4294967295.0, "0:1:1000",
                                                "seed of the planner's random numbers; 0 draws one"});
        }
    };

} // namespace ctopprm
