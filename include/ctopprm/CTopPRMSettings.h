#pragma once

/// \file
/// Every setting of ctopprm::CTopPRM, its default, unit and valid range, in
/// one place: the planner's declareParam, the scene files, the command line
/// and the benchmarks all read them from here.

#include <ctopprm/PlannerSettings.h>

namespace ctopprm
{
    /// The settings of CTopPRM: the shared ones (MultiPathSettings) and those
    /// of its own stages. Defaults are the paper's windows settings (Novosad,
    /// Penicka and Vonasek, RA-L 2023, Table I and the authors' configuration
    /// files); the valid range of each is in forEachField().
    struct CTopPRMSettings : MultiPathSettings
    {
        /// Nearest neighbours each sample tries to connect to, itself not
        /// counted (the authors' k = 14 counts the sample itself).
        unsigned int neighbours{13};
        /// At most this share of each batch of samples comes from the bridge
        /// test (Hsu et al., ICRA 2003): the midpoint of two invalid states
        /// near each other, kept when valid, lies in a narrow passage. A
        /// departure from the paper's uniform informed samples: a window the
        /// uniform samples leave without an edge through it is a class no
        /// later stage can find (docs/benchmarks.md, "Bridge samples").
        /// 0: uniform only, as the paper.
        double bridgeShare{0.1};
        /// Bridge tests tried per sample of a batch; those the tests do not
        /// fill are uniform samples. Each test costs one to three validity
        /// checks.
        unsigned int bridgeAttempts{20};
        /// The deviation of a bridge's second end from its first, in mean
        /// sample spacings ((measure of the sampled region / samples)^(1/d),
        /// d the space's dimension).
        double bridgeScale{2.0};
        /// M: the clustering stops at this many clusters.
        unsigned int maxClusters{9};
        /// Below this many clusters a centroid is added even when every pair of
        /// clusters is deformable; at most maxClusters.
        unsigned int minClusters{4};
        /// kappa_p: the path search drops a branch longer than kappa_p x the
        /// roadmap's shortest path (unitless).
        double kappaP{1.8};
        /// The path search stops after this many raw paths. Each is shortened
        /// before it is filtered, so this bounds the filtering time (about 5 us
        /// a path on the poles, which fill it); fewer raw paths, fewer classes
        /// (docs/benchmarks.md, "Why the last two targets are out of reach").
        unsigned int maxRawPaths{500};
        /// 0: the search returns the simple paths of the cluster graph, as the
        /// paper. 1: then also the paths that pass one cluster twice, up to
        /// max_raw_paths in all: a cluster that spans a window is left and re-entered
        /// by a way round through another window. More classes on the
        /// windows maps with three windows in a wall, at the price of more
        /// raw paths to filter (docs/benchmarks.md, "Paths through a cluster twice").
        unsigned int clusterRevisits{1};
        /// 0: one pass, as the paper. 1: anytime - while the termination
        /// condition leaves time after a pass, grow the roadmap by `samples`
        /// more vertices, cluster and search it again, and merge the new
        /// classes into the solutions (each new class is reported through the
        /// ProblemDefinition's intermediate-solution callback), so the classes
        /// found grow with the time given. Runs then repeat for a seed only
        /// as far as the same number of rounds fits in the time (max_rounds
        /// makes them repeat whatever the time, given enough).
        unsigned int anytime{0};
        /// Anytime planning stops after this many passes, the first included;
        /// 0: no limit but the termination condition.
        unsigned int maxRounds{0};

        /// Throws std::invalid_argument naming the first field out of range,
        /// or min_clusters above max_clusters.
        void validate() const;

        /// Calls \p visit with a SettingField for every setting, in a fixed order.
        template <typename Visitor> static void forEachField(Visitor &&visit)
        {
            using S = CTopPRMSettings;
            forEachSharedField<S>(visit);
            visit(SettingField<S, unsigned int>{"neighbours", &S::neighbours, 1, 1000, "1:1:50"});
            visit(SettingField<S, double>{"bridge_share", &S::bridgeShare, 0, 1, "0.:0.05:1."});
            visit(SettingField<S, unsigned int>{"bridge_attempts", &S::bridgeAttempts, 0, 1e6, "0:1:1000"});
            visit(SettingField<S, double>{"bridge_scale", &S::bridgeScale, 1e-6, 1e3, "0.25:0.25:10."});
            visit(SettingField<S, unsigned int>{"max_clusters", &S::maxClusters, 2, 1e5, "2:1:100"});
            visit(SettingField<S, unsigned int>{"min_clusters", &S::minClusters, 2, 1e5, "2:1:100"});
            visit(SettingField<S, double>{"kappa_p", &S::kappaP, 1, 100, "1.:0.1:5."});
            visit(SettingField<S, unsigned int>{"max_raw_paths", &S::maxRawPaths, 1, 1e6, "10:10:100000"});
            visit(SettingField<S, unsigned int>{"cluster_revisits", &S::clusterRevisits, 0, 1, "0:1:1"});
            visit(SettingField<S, unsigned int>{"anytime", &S::anytime, 0, 1, "0:1:1"});
            visit(SettingField<S, unsigned int>{"max_rounds", &S::maxRounds, 0, 1e6, "0:1:100"});
        }
    };
} // namespace ctopprm
