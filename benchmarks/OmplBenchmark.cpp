// ctopprm's planners next to OMPL's PRM family in OMPL's own benchmarking
// tool, on every shipped scene and query. Writes one .log per query for
// Debian's ompl_benchmark_statistics (Planner Arena's SQLite format).

#include <ctopprm/CTopPRM.h>
#include <ctopprm/PlannerRegistry.h>
#include <ctopprm/scene/GateLabeller.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <set>

namespace fs = std::filesystem;
using namespace ctopprm;

int main(int argc, char **argv)
{
    unsigned int runs = 20;
    double timeLimit = 5.0;
    std::string out = "benchmark-results/ompl";
    std::string scenes = CTOPPRM_SCENES_DIR;
    std::vector<std::string> only;
    std::vector<std::string> planners{"CTopPRM", "RAPTOR",  "BlockingSpheres", "P-D-PRM",
                                      "PRM",     "LazyPRM", "PRMstar",         "LazyPRMstar"};
    CLI::App app{"ctopprm's planners and OMPL's PRM family in ompl::tools::Benchmark"};
    app.add_option("--runs", runs, "runs per planner and query")->capture_default_str();
    app.add_option("--time-limit", timeLimit, "seconds per run")->capture_default_str();
    app.add_option("--out", out, "folder of the .log files")->capture_default_str();
    app.add_option("--scenes", scenes, "folder of scene files")->capture_default_str();
    app.add_option("--only", only, "scene names to run")->delimiter(',');
    app.add_option("--planners", planners, "planners (comma separated)")->delimiter(',')->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    try
    {
        fs::create_directories(out);
        std::vector<fs::path> files;
        for (const auto &entry : fs::directory_iterator(scenes))
            if (entry.path().extension() == ".yaml")
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const auto &file : files)
        {
            const auto scene = scene::loadScene(file.string());
            if (!only.empty() && std::find(only.begin(), only.end(), scene.name) == only.end())
                continue;
            for (const auto &query : scene.queries)
            {
                auto ss = scene::makeSimpleSetup(scene, query);
                const std::string name = scene.name + "-" + query.name;
                ompl::tools::Benchmark benchmark(*ss, name);
                for (const auto &planner : planners)
                {
                    auto p = makePlanner(planner, ss->getSpaceInformation());
                    applySettings(*p, query.settings, OtherSettings::skip);
                    benchmark.addPlanner(p);
                }
                const scene::RobotPosition position = scene.robotPosition();
                benchmark.setPostRunEvent([&](const ompl::base::PlannerPtr &,
                                              ompl::tools::Benchmark::RunProperties &run) {
                    std::set<std::string> classes;
                    std::size_t exact = 0;
                    for (const auto &s : ss->getProblemDefinition()->getSolutions())
                    {
                        if (s.approximate_)
                            continue;
                        ++exact;
                        classes.insert(scene::labelText(
                            scene::gateLabel(*s.path_->as<ompl::geometric::PathGeometric>(), position, scene.gates)));
                    }
                    run["solution paths INTEGER"] = std::to_string(exact);
                    run["gate classes INTEGER"] = std::to_string(classes.size());
                });
                // Simplification off: the stored paths are the planners' own.
                // No console copy: OMPL writes it, empty at this log level, to
                // a file named after the host and the time in the working
                // folder, not in --out.
                benchmark.benchmark(
                    ompl::tools::Benchmark::Request(timeLimit, 8192.0, runs, 0.05, false, false, false));
                const auto log = (fs::path(out) / (name + ".log")).string();
                if (!benchmark.saveResultsToFile(log.c_str()))
                    throw std::runtime_error("cannot write " + log);
                std::cerr << log << "\n";
            }
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "ctopprm_ompl_benchmark: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
