// Reliability over many solves in one process: memory must stay flat, and
// every solve must return close to its time limit when the limit is what
// stops it (a fine UVD resolution, a huge roadmap, anytime rounds).

#include <ctopprm/CTopPRM.h>
#include <ctopprm/PlannerRegistry.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <unistd.h>
#include <vector>

using namespace ctopprm;

namespace
{
    /// The process's resident memory, in MiB (Linux).
    double residentMiB()
    {
        std::ifstream statm("/proc/self/statm");
        long pages = 0, resident = 0;
        statm >> pages >> resident;
        return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
    }

    /// Seconds one solve of \p query by \p plannerName took with \p settings and \p limit.
    double solve(const std::string &plannerName, const scene::Scene &scene, const scene::Query &query,
                 const NamedSettings &settings, double limit)
    {
        auto ss = scene::makeSimpleSetup(scene, query);
        auto planner = makePlanner(plannerName, ss->getSpaceInformation());
        applySettings(*planner, query.settings, OtherSettings::skip);
        applySettings(*planner, settings, OtherSettings::refuse);
        ss->setPlanner(planner);
        const auto began = ompl::time::now();
        ss->solve(ompl::base::timedPlannerTerminationCondition(limit));
        return ompl::time::seconds(ompl::time::now() - began);
    }
} // namespace

int main(int argc, char **argv)
{
    unsigned int solves = 3000;
    unsigned int limitedRuns = 10;
    std::string scenePath = std::string(CTOPPRM_SCENES_DIR) + "/windows-1-3-1.yaml";
    CLI::App app{"Many solves in one process: resident memory, and how far past its limit a limited solve returns"};
    app.add_option("--solves", solves, "one-pass solves for the memory soak")->capture_default_str();
    app.add_option("--limited-runs", limitedRuns, "runs of each time-limited case")->capture_default_str();
    app.add_option("--scene", scenePath, "scene file")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    try
    {
        const auto scene = scene::loadScene(scenePath);
        const auto &query = scene.defaultQuery();
        std::cout << "## Soak: " << solves << " solves of " << scene.name << " in one process\n\n"
                  << "| solves | resident MiB |\n|---|---|\n";
        for (unsigned int i = 1; i <= solves; ++i)
        {
            solve("CTopPRM", scene, query, {{"seed", std::to_string(i)}}, 10.0);
            if (i == 1 || i % std::max(1u, solves / 6) == 0)
                std::cout << "| " << i << " | " << std::fixed << std::setprecision(1) << residentMiB() << " |\n";
        }
        std::cout << "\n## Termination: how far past the limit a solve returns (ms)\n\n"
                  << "| planner | case | limit s | median over | max over |\n|---|---|---|---|---|\n";
        const std::vector<std::pair<std::string, NamedSettings>> cases{
            {"samples=1000000", {{"samples", "1000000"}}},
            {"uvd_resolution=1e-4", {{"uvd_resolution", "1e-4"}}},
            {"anytime=1", {{"anytime", "1"}}}};
        for (const std::string plannerName : {"CTopPRM", "RAPTOR", "BlockingSpheres", "P-D-PRM"})
            for (const auto &[name, settings] : cases)
            {
                // Only CTopPRM has anytime rounds.
                if (plannerName != "CTopPRM" && settings.front().first == "anytime")
                    continue;
                for (const double limit : {0.1, 1.0})
                {
                    std::vector<double> over;
                    for (unsigned int run = 1; run <= limitedRuns; ++run)
                    {
                        NamedSettings seeded = settings;
                        seeded.emplace_back("seed", std::to_string(run));
                        over.push_back(1000.0 * (solve(plannerName, scene, query, seeded, limit) - limit));
                    }
                    std::sort(over.begin(), over.end());
                    std::cout << "| " << plannerName << " | " << name << " | " << limit << " | " << std::setprecision(1)
                              << over[over.size() / 2] << " | " << over.back() << " |\n";
                }
            }
    }
    catch (const std::exception &e)
    {
        std::cerr << "ctopprm_soak: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
