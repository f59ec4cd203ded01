#pragma once

/// \file
/// The blocking-spheres planner, one of the paper's comparison methods.

#include <ctopprm/MultiPathPlanner.h>

#include <memory>

namespace ctopprm
{
    /// Settings of BlockingSpheresPRM: the shared ones (MultiPathSettings)
    /// and its own; defaults follow the CTopPRM authors' re-implementation on
    /// the windows maps, the valid ranges are in forEachField().
    struct BlockingSpheresSettings : MultiPathSettings
    {
        /// Nearest neighbours each sample tries to connect to, itself not counted.
        unsigned int neighbours{13};
        /// Dijkstra-and-block rounds.
        unsigned int maxPaths{30};
        /// 1: the one-level splice recursion after the rounds; 0: none.
        unsigned int splice{1};

        /// Throws std::invalid_argument naming the first field out of range.
        void validate() const { checkRanges(*this); }

        template <typename Visitor> static void forEachField(Visitor &&visit)
        {
            using S = BlockingSpheresSettings;
            forEachSharedField<S>(visit);
            visit(SettingField<S, unsigned int>{"neighbours", &S::neighbours, 1, 1000, "1:1:50"});
            visit(SettingField<S, unsigned int>{"max_paths", &S::maxPaths, 1, 1e4, "1:1:100"});
            visit(SettingField<S, unsigned int>{"splice", &S::splice, 0, 1, "0:1:1"});
        }
    };

    /**
     * \brief The blocking-spheres search (the paper's "B. spheres") of R. Penicka and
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
    class BlockingSpheresPRM : public PlannerWithSettings<BlockingSpheresSettings>
    {
    public:
        explicit BlockingSpheresPRM(const ompl::base::SpaceInformationPtr &si);
        ~BlockingSpheresPRM() override;

        /// The roadmap; vertex tag 1 where a blocking sphere removed the vertex.
        void getPlannerData(ompl::base::PlannerData &data) const override;

    protected:
        bool buildRoadmap(const SolveContext &context) override;
        RawPaths findRawPaths(const SolveContext &context) override;
        std::optional<ompl::geometric::PathGeometric> roadmapPath() const override;
        void releaseRun() override;

    private:
        struct Run;
        std::unique_ptr<Run> run_;
    };
} // namespace ctopprm
