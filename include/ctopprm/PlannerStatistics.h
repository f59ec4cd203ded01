#pragma once

/// \file
/// The figures a multi-path planner reports about its last solve: one table
/// of names, read by the progress properties, the benchmarks and the tests.

#include <array>
#include <atomic>
#include <cstddef>

namespace ctopprm
{
    /// One figure of a solve. Adding one is a line here and a row in
    /// statisticTable below; the stage that knows it reports it.
    enum class Statistic : std::size_t
    {
        roadmapVertices,
        roadmapEdges,
        clusters,
        uvdChecks,
        rawPaths,
        distinctPaths,
        roadmapMs,
        clusteringMs,
        pathSearchMs,
        filteringMs,
        roadmapStateChecks,
        roadmapMotionChecks,
        clusteringStateChecks,
        clusteringMotionChecks,
        pathSearchStateChecks,
        pathSearchMotionChecks,
        filteringStateChecks,
        filteringMotionChecks,
        rounds,
        roadmapHullChecks,
        clusteringHullChecks,
        pathSearchHullChecks,
        filteringHullChecks,
    };

    /// How a statistic is published: its OMPL progress-property name (the last
    /// word is OMPL's type) and whether only the clustering planner has it.
    struct StatisticInfo
    {
        Statistic id;
        const char *property;
        bool clusteringOnly;
    };

    /// Every statistic, in the order of the enum.
    inline constexpr std::array<StatisticInfo, 23> statisticTable{{
        {Statistic::roadmapVertices, "roadmap vertices INTEGER", false},
        {Statistic::roadmapEdges, "roadmap edges INTEGER", false},
        {Statistic::clusters, "clusters INTEGER", true},
        {Statistic::uvdChecks, "uvd checks INTEGER", false},
        {Statistic::rawPaths, "raw paths INTEGER", false},
        {Statistic::distinctPaths, "distinct paths INTEGER", false},
        {Statistic::roadmapMs, "roadmap time ms REAL", false},
        {Statistic::clusteringMs, "clustering time ms REAL", true},
        {Statistic::pathSearchMs, "path search time ms REAL", false},
        {Statistic::filteringMs, "filtering time ms REAL", false},
        {Statistic::roadmapStateChecks, "roadmap state checks INTEGER", false},
        {Statistic::roadmapMotionChecks, "roadmap motion checks INTEGER", false},
        {Statistic::clusteringStateChecks, "clustering state checks INTEGER", true},
        {Statistic::clusteringMotionChecks, "clustering motion checks INTEGER", true},
        {Statistic::pathSearchStateChecks, "path search state checks INTEGER", false},
        {Statistic::pathSearchMotionChecks, "path search motion checks INTEGER", false},
        {Statistic::filteringStateChecks, "filtering state checks INTEGER", false},
        {Statistic::filteringMotionChecks, "filtering motion checks INTEGER", false},
        {Statistic::rounds, "rounds INTEGER", false},
        {Statistic::roadmapHullChecks, "roadmap hull checks INTEGER", false},
        {Statistic::clusteringHullChecks, "clustering hull checks INTEGER", true},
        {Statistic::pathSearchHullChecks, "path search hull checks INTEGER", false},
        {Statistic::filteringHullChecks, "filtering hull checks INTEGER", false},
    }};

    /// The figures of one stage of the solve outline: its time and the
    /// validity (state) and motion checks it asked of the space information,
    /// and the hulls it asked a HullValidator to certify.
    struct StageStatistics
    {
        Statistic ms;
        Statistic stateChecks;
        Statistic motionChecks;
        Statistic hullChecks;
    };

    inline constexpr StageStatistics roadmapStage{Statistic::roadmapMs, Statistic::roadmapStateChecks,
                                                  Statistic::roadmapMotionChecks, Statistic::roadmapHullChecks};
    inline constexpr StageStatistics clusteringStage{Statistic::clusteringMs, Statistic::clusteringStateChecks,
                                                     Statistic::clusteringMotionChecks,
                                                     Statistic::clusteringHullChecks};
    inline constexpr StageStatistics pathSearchStage{Statistic::pathSearchMs, Statistic::pathSearchStateChecks,
                                                     Statistic::pathSearchMotionChecks,
                                                     Statistic::pathSearchHullChecks};
    inline constexpr StageStatistics filteringStage{Statistic::filteringMs, Statistic::filteringStateChecks,
                                                    Statistic::filteringMotionChecks, Statistic::filteringHullChecks};

    /**
     * \brief The statistics of one solve. Stages report into it while the solve
     * runs; OMPL's Benchmark reads it from its progress thread at the same
     * time, so every value is atomic. Counts are whole numbers, times are in
     * milliseconds.
     */
    class PlannerStatistics
    {
    public:
        PlannerStatistics() { reset(); }
        PlannerStatistics(const PlannerStatistics &other) { *this = other; }
        PlannerStatistics &operator=(const PlannerStatistics &other)
        {
            for (std::size_t i = 0; i < values_.size(); ++i)
                values_[i].store(other.values_[i].load());
            return *this;
        }

        double operator[](Statistic s) const { return values_[index(s)].load(); }
        void set(Statistic s, double value) { values_[index(s)].store(value); }
        /// Adds \p value; only the solving thread writes, so load and store suffice.
        void add(Statistic s, double value) { set(s, (*this)[s] + value); }
        void reset()
        {
            for (auto &v : values_)
                v.store(0.0);
        }

    private:
        static constexpr std::size_t index(Statistic s) { return static_cast<std::size_t>(s); }
        std::array<std::atomic<double>, statisticTable.size()> values_;
    };
} // namespace ctopprm
