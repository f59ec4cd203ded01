#pragma once

/// \file
/// The part two of the paper's comparison methods share: a guard-connector
/// visibility roadmap searched for every simple path.

#include <ctopprm/MultiPathPlanner.h>

#include <memory>

namespace ctopprm
{
    class VisibilityGraph;

    /// Settings of the visibility-roadmap planners (RaptorTopoPRM,
    /// PathDeformationPRM): the shared ones (MultiPathSettings) and the
    /// search's; defaults follow the CTopPRM authors' re-implementations on
    /// the windows maps, the valid ranges are in forEachField().
    struct VisibilityPRMSettings : MultiPathSettings
    {
        /// The search keeps at most this many raw paths (RAPTOR's original: 300).
        unsigned int maxRawPaths{2000};

        /// Throws std::invalid_argument naming the first field out of range.
        void validate() const { checkRanges(*this); }

        template <typename Visitor> static void forEachField(Visitor &&visit)
        {
            using S = VisibilityPRMSettings;
            forEachSharedField<S>(visit);
            visit(SettingField<S, unsigned int>{"max_raw_paths", &S::maxRawPaths, 1, 1e6, "10:10:100000"});
        }
    };

    /// A multi-path planner whose roadmap is a visibility graph of guards and
    /// connectors, grown from the start and the goal guard by the derived
    /// planner's rule; its raw paths are every simple start-goal path of that
    /// graph (up to max_raw_paths).
    class VisibilityRoadmapPlanner : public PlannerWithSettings<VisibilityPRMSettings>
    {
    public:
        ~VisibilityRoadmapPlanner() override;

        /// Guards (tag 1), connectors (tag 0) and their edges.
        void getPlannerData(ompl::base::PlannerData &data) const override;

    protected:
        VisibilityRoadmapPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name);

        /// Adds samples to \p graph by the planner's rule; true once start and goal are connected.
        virtual bool growGraph(VisibilityGraph &graph, const SolveContext &context) = 0;

        bool buildRoadmap(const SolveContext &context) override;
        RawPaths findRawPaths(const SolveContext &context) override;
        void releaseRun() override;

    private:
        std::unique_ptr<VisibilityGraph> graph_;
    };
} // namespace ctopprm
