#pragma once

/// \file
/// Where a planner loses a class of paths: for each of a scene's known
/// classes (gate labels), the stage of a solve after which no candidate
/// path of that class was left.

#include <ctopprm/PathStage.h>
#include <ctopprm/scene/RobotPosition.h>
#include <ctopprm/scene/Scene.h>

#include <ompl/base/PlannerData.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ctopprm::scene
{
    /// The stage that dropped a class's last candidate path for good, in the
    /// order a solve runs them. A class missing from the raw paths and back
    /// after the shortening (a raw path through a cluster twice, shortened into
    /// the class) was not lost.
    enum class Loss
    {
        roadmap,    ///< no start-goal path of the roadmap has the class's label
        search,     ///< the roadmap has one, but no raw path of the search
        shortening, ///< a raw path had it, no shortened one
        prune,      ///< pruning by kappa_s dropped the last path of it
        uvdFilter,  ///< keeping one path per UVD class dropped it (into another class)
        none        ///< the class is among the returned paths
    };

    /// "roadmap", "search", "shortening", "prune", "uvd filter", "found".
    const char *lossName(Loss loss);

    /// Whether \p roadmap (a planner's PlannerData: its start, goal, vertices
    /// and edges) holds a start-goal walk whose gate label is \p label; each
    /// edge is labelled as a straight segment.
    bool roadmapHasLabel(const ompl::base::PlannerData &roadmap, const RobotPosition &position,
                         const std::vector<Gate> &gates, const std::vector<std::string> &label);

    /**
     * \brief The loss funnel of one solve: give observer() to the planner
     * (MultiPathPlanner::setPathsObserver) before it solves, then ask
     * losses() with its PlannerData.
     */
    class LossFunnel
    {
    public:
        explicit LossFunnel(const Scene &scene);

        /// Records the gate labels of the paths at each stage; keeps a reference to this funnel.
        PathsObserver observer();

        /// For each of the scene's classes, in its order, where it was lost.
        std::vector<Loss> losses(const ompl::base::PlannerData &roadmap) const;

    private:
        const Scene &scene_;
        std::vector<std::pair<PathStage, std::set<std::string>>> stages_;
    };
} // namespace ctopprm::scene
