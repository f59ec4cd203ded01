#pragma once

#include <ctopprm/scene/Scene.h>

#include <ompl/geometric/PathGeometric.h>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ctopprm::cli
{
    /// What an SVG shows besides the scene: the stages of CTopPRM (the paper's Fig. 2).
    struct SvgLayers
    {
        bool roadmap{false};      ///< roadmap vertices and edges
        bool clusters{false};     ///< vertices coloured by cluster, centroids
        bool clusterGraph{false}; ///< the cluster graph between centroids
        bool paths{true};         ///< the returned paths

        bool needPlannerData() const { return roadmap || clusters || clusterGraph; }
    };

    /// The longest --time-limit, in seconds (a year): OMPL's timed
    /// termination condition overflows long before infinity.
    inline constexpr double maxTimeLimit = 365.0 * 24 * 3600;

    struct PlanOptions
    {
        std::string scenePath;
        std::optional<std::string> query; ///< none: the scene's first query
        std::string planner{"CTopPRM"};
        unsigned int seed{1};
        double timeLimit{10.0}; ///< seconds
        std::string jsonPath;   ///< empty: none
        std::string svgPath;    ///< empty: none
        std::string htmlPath;   ///< empty: none
        SvgLayers layers;
        std::optional<scene::MotionCheck> motionCheck; ///< empty: the scene's
        std::vector<std::string> overrides;            ///< "name=value" planner parameters
    };

    /// One returned path, as the command line reports it.
    struct PlannedPath
    {
        double length{};
        std::vector<std::string> label;
        std::vector<std::vector<double>> states;
        std::vector<Eigen::Vector3d> points; ///< the robot's centre in the scene
    };

    struct PlanResult
    {
        std::string planner;
        std::string status;
        bool solved{false};
        double planningTime{}; ///< seconds
        std::vector<PlannedPath> paths;
        std::vector<std::pair<std::string, std::string>> properties; ///< the planner's own figures
    };

    /// \p path as the command line reports it: length, gate label, states and the robot's centres.
    PlannedPath plannedPath(const ompl::geometric::PathGeometric &path, const scene::Scene &scene,
                            const scene::RobotPosition &position);

    /// Plans, prints a report to \p out, writes the requested files. Returns
    /// 0 when a path was found, 1 when none was. Throws scene::SceneError or
    /// std::invalid_argument for bad input, before any file is written.
    int runPlan(const PlanOptions &options, std::ostream &out);
} // namespace ctopprm::cli
