#include "cli/CheckCommand.h"
#include "cli/PlanCommand.h"

#include <ctopprm/PlannerRegistry.h>
#include <ctopprm/scene/SceneError.h>

#include <ompl/util/Console.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>

namespace
{
    std::string joined(const std::vector<std::string> &names)
    {
        std::string text;
        for (const auto &n : names)
            text += (text.empty() ? "" : ", ") + n;
        return text;
    }
} // namespace

int main(int argc, char **argv)
{
    using ctopprm::cli::PlanOptions;
    CLI::App app{"ctopprm: several topologically distinct paths with CTopPRM on OMPL"};
    app.require_subcommand(1);
    bool verbose = false;
    app.add_flag("-v,--verbose", verbose, "show OMPL's informational messages");

    PlanOptions plan;
    std::string motion;
    auto *planCmd = app.add_subcommand("plan", "plan a query of a scene and report every distinct path");
    planCmd->add_option("scene", plan.scenePath, "scene file (YAML)")->required();
    planCmd->add_option("-q,--query", plan.query, "query name (default: the scene's first)");
    planCmd->add_option("-p,--planner", plan.planner, "planner: " + joined(ctopprm::plannerNames()))
        ->capture_default_str();
    planCmd->add_option("-s,--seed", plan.seed, "random seed")->capture_default_str();
    planCmd->add_option("-t,--time-limit", plan.timeLimit, "time limit in seconds")->capture_default_str();
    planCmd->add_option("--json", plan.jsonPath, "write the paths and timings as JSON to this file");
    planCmd->add_option("--svg", plan.svgPath, "draw the scene and the paths as SVG to this file");
    planCmd->add_option("--html", plan.htmlPath,
                        "write an interactive 3D page of the scene, the paths, the roadmap and its clusters");
    bool drawClusters = false;
    planCmd->add_flag("--draw-clusters", drawClusters,
                      "draw the roadmap, its clusters and the cluster graph under the paths");
    std::vector<std::string> layers;
    planCmd
        ->add_option("--layers", layers,
                     "what the SVG shows, comma separated: roadmap, clusters, graph, paths (default: paths)")
        ->delimiter(',')
        ->check(CLI::IsMember({"roadmap", "clusters", "graph", "paths"}));
    planCmd
        ->add_option("--motion-validator", motion,
                     "swept_sphere, discrete or discrete_uninflated (default: the scene's)")
        ->check(CLI::IsMember(ctopprm::scene::motionCheckNames));
    planCmd->add_option("--set", plan.overrides, "planner parameter NAME=VALUE (repeatable)");

    std::string checkPath;
    auto *checkCmd = app.add_subcommand("check", "validate a scene file and print its summary");
    checkCmd->add_option("scene", checkPath, "scene file (YAML)")->required();

    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::CallForHelp &e)
    {
        return app.exit(e);
    }
    catch (const CLI::ParseError &e)
    {
        std::cerr << "ctopprm: " << e.what() << "\n";
        return 2;
    }

    ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
    try
    {
        if (*checkCmd)
        {
            ctopprm::cli::runCheck(checkPath, std::cout);
            return 0;
        }
        if (drawClusters)
            plan.layers = {true, true, true, true};
        if (!layers.empty())
        {
            auto has = [&](const char *name) { return std::find(layers.begin(), layers.end(), name) != layers.end(); };
            plan.layers = {has("roadmap"), has("clusters"), has("graph"), has("paths")};
        }
        if (!motion.empty())
            plan.motionCheck = ctopprm::scene::parseMotionCheck(motion);
        return ctopprm::cli::runPlan(plan, std::cout);
    }
    catch (const ctopprm::scene::SceneError &e)
    {
        std::cerr << "ctopprm: " << e.what() << "\n";
    }
    catch (const std::exception &e)
    {
        std::cerr << "ctopprm: " << e.what() << "\n";
    }
    return 2;
}
