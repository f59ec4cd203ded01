// Reproduces the paper's Table II (windows) and Table III (poles, building)
// with ctopprm's planners, next to the paper's own numbers, and the data of
// its figures on windows 1-3-1. See docs/benchmarks.md.

#include "PaperNumbers.h"
#include "cli/AtomicFile.h"
#include "cli/HtmlWriter.h"
#include "cli/PlanCommand.h"
#include "cli/RoadmapOverlay.h"

#include <ctopprm/MultiPathPlanner.h>
#include <ctopprm/PlannerRegistry.h>
#include <ctopprm/scene/GateLabeller.h>
#include <ctopprm/scene/LossFunnel.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using namespace ctopprm;

namespace
{
    struct Options
    {
        unsigned int runs{100};
        std::vector<std::string> planners{"CTopPRM", "RAPTOR",  "BlockingSpheres", "P-D-PRM",
                                          "PRM",     "LazyPRM", "PRMstar",         "LazyPRMstar"};
        std::vector<std::string> validators{"swept_sphere", "discrete"};
        std::string scenes{CTOPPRM_SCENES_DIR};
        std::vector<std::string> only;
        /// kappa_s on the windows maps: a number, or "own" for each scene's own
        /// (raised to 1.6 on 1-3-0, whose own 1.4 prunes two classes by design).
        std::string windowsKappaS{"1.8"};
        unsigned int sweepRuns{20};
        std::vector<unsigned int> sweepSamples{100, 250, 500, 750, 1000, 1500, 2000};
        std::string out{"benchmark-results"};
        double timeLimit{10.0};
        /// Settings given to every planner that has them, after the scenes' own.
        NamedSettings overrides;
        bool plots{true};
        /// The runs drawn as 3D pages, "QUERY:PLANNER:SEED" (every validator).
        std::vector<std::string> htmlRuns;
        scene::CollisionBackend collisionBackend{scene::CollisionBackend::Analytic};
    };

    struct Experiment
    {
        scene::Scene scene;
        std::size_t query;
        std::string family; ///< windows, poles or building
        std::string map;    ///< the windows map, e.g. 1-3-1
    };

    struct Run
    {
        std::string planner;
        std::string scene;
        std::string query;
        std::string validator;
        unsigned int seed{};
        unsigned int samples{};
        std::string status;
        double ms{};
        PlannerStatistics stats;
        bool multiPath{false};
        std::vector<std::pair<double, std::string>> paths; ///< length, gate label
        std::vector<scene::Loss> losses;                   ///< per class of the scene, where it was lost
    };

    scene::MotionCheck motionCheck(const std::string &name)
    {
        return *scene::parseMotionCheck(name);
    }

    Run runOnce(const Experiment &e, const std::string &plannerName, const std::string &validator, unsigned int seed,
                const Options &options, unsigned int samples = 0)
    {
        const auto &query = e.scene.queries[e.query];
        auto ss = scene::makeSimpleSetup(e.scene, query, motionCheck(validator), options.collisionBackend);
        auto planner = makePlanner(plannerName, ss->getSpaceInformation());
        NamedSettings settings = query.settings;
        settings.emplace_back("seed", std::to_string(seed));
        // Counting classes needs a kappa_s that admits every class of the map.
        if (e.family == "windows" && options.windowsKappaS != "own")
            settings.emplace_back("kappa_s", options.windowsKappaS);
        else if (e.family == "windows" && e.map == "1-3-0")
            settings.emplace_back("kappa_s", "1.6");
        if (samples > 0)
            settings.emplace_back("samples", std::to_string(samples));
        settings.insert(settings.end(), options.overrides.begin(), options.overrides.end());
        applySettings(*planner, settings, OtherSettings::skip);
        auto &params = planner->params();
        ss->setPlanner(planner);
        ss->setup();
        Run run;
        run.planner = planner->getName();
        run.scene = e.scene.name;
        run.query = query.name;
        run.validator = validator;
        run.seed = seed;
        run.samples =
            params.hasParam("samples") ? static_cast<unsigned int>(std::stoul(params["samples"].getValue())) : 0;
        auto *multi = dynamic_cast<MultiPathPlanner *>(planner.get());
        scene::LossFunnel funnel(e.scene);
        if (multi != nullptr && !e.scene.classes.empty())
            multi->setPathsObserver(funnel.observer());
        const auto began = ompl::time::now();
        const auto status = ss->solve(ompl::base::timedPlannerTerminationCondition(options.timeLimit));
        run.ms = 1000.0 * ompl::time::seconds(ompl::time::now() - began);
        run.status = status.asString();
        if (multi != nullptr)
        {
            run.multiPath = true;
            run.stats = multi->statistics();
            if (!e.scene.classes.empty())
            {
                ompl::base::PlannerData data(ss->getSpaceInformation());
                planner->getPlannerData(data);
                run.losses = funnel.losses(data);
            }
        }
        const scene::RobotPosition position = e.scene.robotPosition();
        std::vector<cli::PlannedPath> planned;
        if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
            for (const auto &s : ss->getProblemDefinition()->getSolutions())
            {
                planned.push_back(cli::plannedPath(*s.path_->as<ompl::geometric::PathGeometric>(), e.scene, position));
                run.paths.emplace_back(planned.back().length, scene::labelText(planned.back().label));
            }
        const auto drawn = query.name + ":" + plannerName + ":" + std::to_string(seed);
        if (std::find(options.htmlRuns.begin(), options.htmlRuns.end(), drawn) != options.htmlRuns.end())
        {
            ompl::base::PlannerData data(ss->getSpaceInformation());
            planner->getPlannerData(data);
            const auto file = fs::path(options.out) / (e.scene.name + "-" + query.name + "-" + plannerName + "-" +
                                                       validator + "-" + std::to_string(seed) + ".html");
            cli::writeFilesAtomically(
                {{file.string(),
                  cli::renderHtml(e.scene, query, planned, cli::roadmapOverlay(data, position), cli::loadThreeJs())}});
        }
        return run;
    }

    nlohmann::json toJson(const Run &r)
    {
        nlohmann::json paths = nlohmann::json::array();
        for (const auto &[length, label] : r.paths)
            paths.push_back({{"length", length}, {"gates", label}});
        nlohmann::json j{{"planner", r.planner},     {"scene", r.scene}, {"query", r.query},
                         {"validator", r.validator}, {"seed", r.seed},   {"samples", r.samples},
                         {"status", r.status},       {"time_ms", r.ms},  {"paths", paths}};
        if (!r.losses.empty())
        {
            nlohmann::json losses = nlohmann::json::array();
            for (const auto loss : r.losses)
                losses.push_back(scene::lossName(loss));
            j["class_losses"] = losses;
        }
        if (r.multiPath)
            j["stages_ms"] = {{"roadmap", r.stats[Statistic::roadmapMs]},
                              {"clustering", r.stats[Statistic::clusteringMs]},
                              {"path_search", r.stats[Statistic::pathSearchMs]},
                              {"filtering", r.stats[Statistic::filteringMs]}};
        if (r.multiPath)
            for (const auto &[name, stage] :
                 {std::pair{"roadmap", roadmapStage}, std::pair{"clustering", clusteringStage},
                  std::pair{"path_search", pathSearchStage}, std::pair{"filtering", filteringStage}})
                j["stages_checks"][name] = {{"states", r.stats[stage.stateChecks]},
                                            {"motions", r.stats[stage.motionChecks]},
                                            {"hulls", r.stats[stage.hullChecks]}};
        return j;
    }

    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::nan("");
        std::sort(v.begin(), v.end());
        const auto n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    double mean(const std::vector<double> &v)
    {
        return v.empty() ? std::nan("") : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    }

    double stddev(const std::vector<double> &v)
    {
        if (v.size() < 2)
            return 0.0;
        const double m = mean(v);
        double sum = 0.0;
        for (double x : v)
            sum += (x - m) * (x - m);
        return std::sqrt(sum / static_cast<double>(v.size()));
    }

    std::string fixed(double v, int digits)
    {
        if (std::isnan(v))
            return "N/A";
        std::ostringstream s;
        s << std::fixed << std::setprecision(digits) << v;
        return s.str();
    }

    std::vector<Experiment> experiments(const Options &options)
    {
        std::vector<Experiment> list;
        auto wanted = [&](const std::string &name) {
            return options.only.empty() ||
                   std::find(options.only.begin(), options.only.end(), name) != options.only.end();
        };
        for (const auto *map : {"0-2-0", "1-2-0", "1-2-1", "1s-2-1s", "0-3-0", "1-3-0", "1-3-1", "1s-3-1s"})
            if (wanted(std::string("windows-") + map))
                list.push_back({scene::loadScene(options.scenes + "/windows-" + map + ".yaml"), 0, "windows", map});
        for (const auto *family : {"poles", "building"})
            if (wanted(family))
            {
                const auto s = scene::loadScene(options.scenes + "/" + family + ".yaml");
                for (std::size_t q = 0; q < s.queries.size(); ++q)
                    list.push_back({s, q, family, ""});
            }
        return list;
    }

    /// Table II: per map and planner, time and the success rate of each class.
    void tableII(std::ostream &out, const std::vector<Experiment> &list, const std::vector<Run> &runs,
                 const std::string &validator, const Options &options)
    {
        out << "\n### Table II, windows (" << validator << " motion validator, kappa_s " << options.windowsKappaS
            << ", " << options.runs << " runs)\n\n"
            << "| map | GT | planner | median ms | mean ms | pi_1 % | pi_2 % | pi_3 % | all % | paper ms | paper "
               "pi_1/2/3 "
               "% |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const auto &e : list)
        {
            if (e.family != "windows")
                continue;
            std::vector<std::string> planners;
            for (const auto &r : runs)
                if (r.scene == e.scene.name && r.validator == validator &&
                    std::find(planners.begin(), planners.end(), r.planner) == planners.end())
                    planners.push_back(r.planner);
            for (const auto &planner : planners)
            {
                std::vector<double> ms;
                std::vector<int> hits(e.scene.classes.size(), 0);
                int all = 0;
                for (const auto &r : runs)
                {
                    if (r.scene != e.scene.name || r.validator != validator || r.planner != planner)
                        continue;
                    ms.push_back(r.ms);
                    std::size_t found = 0;
                    for (std::size_t k = 0; k < e.scene.classes.size(); ++k)
                    {
                        const bool hit = std::any_of(r.paths.begin(), r.paths.end(),
                                                     [&](const auto &p) { return p.second == e.scene.classes[k]; });
                        hits[k] += hit;
                        found += hit;
                    }
                    all += found == e.scene.classes.size();
                }
                out << "| " << e.map << " | " << e.scene.classes.size() << " | " << planner << " | "
                    << fixed(median(ms), 1) << " | " << fixed(mean(ms), 1);
                for (std::size_t k = 0; k < 3; ++k)
                    out << " | "
                        << (k < hits.size() ? fixed(100.0 * hits[k] / static_cast<double>(ms.size()), 0) : "-");
                out << " | " << fixed(100.0 * all / static_cast<double>(ms.size()), 0);
                const auto &paper = bench::paperTableII();
                const auto row = paper.find(e.map);
                const auto cell = row == paper.end() ? nullptr : &row->second;
                if (cell != nullptr && cell->count(planner))
                {
                    const auto &p = cell->at(planner);
                    std::string rates;
                    for (double rate : p.rates)
                        rates += (rates.empty() ? "" : "/") + fixed(rate, 0);
                    out << " | " << fixed(p.ms, 0) << " | " << rates << " |\n";
                }
                else
                    out << " | - | - |\n";
            }
        }
    }

    /// Where each class was lost: per map, planner and class, how many runs
    /// lost it first at each stage (scene::LossFunnel).
    void lossFunnel(std::ostream &out, const std::vector<Experiment> &list, const std::vector<Run> &runs,
                    const std::string &validator)
    {
        const std::vector<scene::Loss> order{scene::Loss::none,       scene::Loss::roadmap, scene::Loss::search,
                                             scene::Loss::shortening, scene::Loss::prune,   scene::Loss::uvdFilter};
        out << "\n### Loss funnel, windows (" << validator
            << " motion validator): runs per class by the first stage that lost it\n\n| map | planner | class";
        for (const auto loss : order)
            out << " | " << scene::lossName(loss);
        out << " |\n|---|---|---|---|---|---|---|---|---|\n";
        for (const auto &e : list)
        {
            if (e.family != "windows")
                continue;
            std::vector<std::string> planners;
            for (const auto &r : runs)
                if (r.scene == e.scene.name && r.validator == validator && !r.losses.empty() &&
                    std::find(planners.begin(), planners.end(), r.planner) == planners.end())
                    planners.push_back(r.planner);
            for (const auto &planner : planners)
                for (std::size_t k = 0; k < e.scene.classes.size(); ++k)
                {
                    std::map<scene::Loss, int> counts;
                    for (const auto &r : runs)
                        if (r.scene == e.scene.name && r.validator == validator && r.planner == planner &&
                            k < r.losses.size())
                            ++counts[r.losses[k]];
                    out << "| " << e.map << " | " << planner << " | " << e.scene.classes[k];
                    for (const auto loss : order)
                        out << " | " << counts[loss];
                    out << " |\n";
                }
        }
    }

    /// Table III: per query and planner, time and path counts.
    void tableIII(std::ostream &out, const std::vector<Experiment> &list, const std::vector<Run> &runs,
                  const std::string &validator, const Options &options)
    {
        out << "\n### Table III, poles and building (" << validator << " motion validator, " << options.runs
            << " runs)\n\n"
            << "| query | planner | median ms | best | paths avg +- std | avg length of n shortest | paper ms / best / "
               "avg +- std / length |\n"
            << "|---|---|---|---|---|---|---|\n";
        for (const auto &e : list)
        {
            if (e.family == "windows")
                continue;
            const auto &query = e.scene.queries[e.query].name;
            const std::size_t n = e.family == "poles" ? 4 : 3;
            std::vector<std::string> planners;
            for (const auto &r : runs)
                if (r.scene == e.scene.name && r.query == query && r.validator == validator &&
                    std::find(planners.begin(), planners.end(), r.planner) == planners.end())
                    planners.push_back(r.planner);
            for (const auto &planner : planners)
            {
                std::vector<double> ms, counts, shortest;
                bool allHaveN = true;
                for (const auto &r : runs)
                {
                    if (r.scene != e.scene.name || r.query != query || r.validator != validator || r.planner != planner)
                        continue;
                    ms.push_back(r.ms);
                    counts.push_back(static_cast<double>(r.paths.size()));
                    if (r.paths.size() < n)
                    {
                        allHaveN = false;
                        continue;
                    }
                    double sum = 0.0;
                    for (std::size_t i = 0; i < n; ++i)
                        sum += r.paths[i].first;
                    shortest.push_back(sum / static_cast<double>(n));
                }
                const double best = counts.empty() ? 0.0 : *std::max_element(counts.begin(), counts.end());
                out << "| " << e.family << " " << query << " (n = " << n << ") | " << planner << " | "
                    << fixed(median(ms), 1) << " | " << fixed(best, 0) << " | " << fixed(mean(counts), 2) << " +- "
                    << fixed(stddev(counts), 2) << " | " << (allHaveN ? fixed(mean(shortest), 2) : "N/A");
                const auto &paper = bench::paperTableIII();
                const auto rows = paper.find(e.family);
                if (rows != paper.end() && e.query < rows->second.size() && rows->second[e.query].count(planner))
                {
                    const auto &p = rows->second[e.query].at(planner);
                    out << " | row " << e.query + 1 << ": " << fixed(p.ms, 0) << " / " << p.best << " / "
                        << fixed(p.mean, 2) << " +- " << fixed(p.std, 2) << " / "
                        << (p.nShortest < 0 ? "N/A" : fixed(p.nShortest, 2)) << " |\n";
                }
                else
                    out << " | - |\n";
            }
        }
    }

    /// The least-squares slope of log y against log x.
    double logLogSlope(const std::vector<double> &x, const std::vector<double> &y)
    {
        std::vector<double> lx, ly;
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            lx.push_back(std::log(x[i]));
            ly.push_back(std::log(y[i]));
        }
        const double mx = mean(lx), my = mean(ly);
        double sxy = 0, sxx = 0;
        for (std::size_t i = 0; i < lx.size(); ++i)
        {
            sxy += (lx[i] - mx) * (ly[i] - my);
            sxx += (lx[i] - mx) * (lx[i] - mx);
        }
        return sxy / sxx;
    }

    /// The data of the paper's figure "performance with the increasing number
    /// of samples" on 1-3-1, and a table of it with the slope of the median
    /// time against the samples on a log-log scale, beside the slope N log N
    /// has over the same sample counts.
    void samplesSweep(const Options &options, std::ostream &csv, std::ostream &table)
    {
        const Experiment e{scene::loadScene(options.scenes + "/windows-1-3-1.yaml"), 0, "windows", "1-3-1"};
        csv << "samples,seed,paths,classes,time_ms\n";
        table << "\n### Samples sweep (windows 1-3-1, CTopPRM, swept_sphere, " << options.sweepRuns
              << " runs a point)\n\n| samples | median ms | mean paths | all classes % |\n|---|---|---|---|\n";
        std::vector<double> samples, medians, nLogN;
        for (unsigned int n : options.sweepSamples)
        {
            std::vector<double> ms, paths;
            int all = 0;
            for (unsigned int seed = 1; seed <= options.sweepRuns; ++seed)
            {
                const auto r = runOnce(e, "CTopPRM", "swept_sphere", seed, options, n);
                std::set<std::string> classes;
                for (const auto &p : r.paths)
                    if (std::find(e.scene.classes.begin(), e.scene.classes.end(), p.second) != e.scene.classes.end())
                        classes.insert(p.second);
                csv << n << "," << seed << "," << r.paths.size() << "," << classes.size() << "," << fixed(r.ms, 3)
                    << "\n";
                ms.push_back(r.ms);
                paths.push_back(static_cast<double>(r.paths.size()));
                all += classes.size() == e.scene.classes.size();
            }
            samples.push_back(n);
            medians.push_back(median(ms));
            table << "| " << n << " | " << fixed(medians.back(), 1) << " | " << fixed(mean(paths), 2) << " | "
                  << fixed(100.0 * all / options.sweepRuns, 0) << " |\n";
            nLogN.push_back(n * std::log(static_cast<double>(n)));
        }
        if (samples.size() >= 2)
            table << "\nSlope of log(median ms) against log(samples): " << fixed(logLogSlope(samples, medians), 2)
                  << " (N log N over the same counts: " << fixed(logLogSlope(samples, nLogN), 2) << ")\n";
    }
} // namespace

int main(int argc, char **argv)
{
    Options options;
    CLI::App app{"Reproduce the CTopPRM paper's tables and figures with ctopprm's planners"};
    app.add_option("--runs", options.runs, "runs per planner and query (seeds 1..R)")->capture_default_str();
    app.add_option("--planners", options.planners, "planners (comma separated)")->delimiter(',')->capture_default_str();
    app.add_option("--motion-validators", options.validators, "swept_sphere, discrete and/or discrete_uninflated")
        ->delimiter(',')
        ->check(CLI::IsMember(scene::motionCheckNames))
        ->capture_default_str();
    app.add_option("--scenes", options.scenes, "folder of the paper's scenes")->capture_default_str();
    app.add_option("--only", options.only, "scene names to run (windows-1-3-1, poles, ...)")->delimiter(',');
    app.add_option("--windows-kappa-s", options.windowsKappaS, "kappa_s on the windows maps")->capture_default_str();
    app.add_option("--sweep-runs", options.sweepRuns, "runs per point of the samples sweep (0: none)")
        ->capture_default_str();
    app.add_option("--sweep-samples", options.sweepSamples, "sample counts of the sweep")->delimiter(',');
    app.add_option("--out", options.out, "output folder")->capture_default_str();
    app.add_option("--time-limit", options.timeLimit, "seconds per run")->capture_default_str();
    std::vector<std::string> overrides;
    app.add_option("--set", overrides, "NAME=VALUE: a setting for every planner that has it (repeatable)");
    bool noPlots = false;
    app.add_flag("--no-plots", noPlots, "skip the PNG figures");
    std::string backend = "analytic";
    app.add_option("--collision-backend", backend, "analytic (primitives in closed form) or fcl (everything in FCL)")
        ->check(CLI::IsMember({"analytic", "fcl"}))
        ->capture_default_str();
    app.add_option("--html", options.htmlRuns,
                   "QUERY:PLANNER:SEED: also write that run's interactive 3D page to the output folder (repeatable)");
    CLI11_PARSE(app, argc, argv);
    options.plots = !noPlots;
    options.collisionBackend = backend == "fcl" ? scene::CollisionBackend::Fcl : scene::CollisionBackend::Analytic;
    for (const auto &item : overrides)
    {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
        {
            std::cerr << "ctopprm_paper_tables: --set: expected NAME=VALUE, got '" << item << "'\n";
            return 2;
        }
        options.overrides.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }

    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    try
    {
        fs::create_directories(options.out);
        const auto list = experiments(options);
        std::vector<Run> runs;
        std::ofstream jsonl(fs::path(options.out) / "runs.jsonl");
        for (const auto &validator : options.validators)
            for (const auto &e : list)
                for (const auto &planner : options.planners)
                {
                    for (unsigned int seed = 1; seed <= options.runs; ++seed)
                    {
                        runs.push_back(runOnce(e, planner, validator, seed, options));
                        jsonl << toJson(runs.back()).dump() << "\n";
                    }
                    std::cerr << e.scene.name << " " << e.scene.queries[e.query].name << " " << planner << " "
                              << validator << ": done\n";
                }
        std::ostringstream tables;
        tables << "## Results\n\nCommand: `" << argv[0];
        for (int i = 1; i < argc; ++i)
            tables << " " << argv[i];
        tables << "`\n";
        for (const auto &validator : options.validators)
        {
            tableII(tables, list, runs, validator, options);
            lossFunnel(tables, list, runs, validator);
            tableIII(tables, list, runs, validator, options);
        }
        if (options.sweepRuns > 0)
        {
            std::ofstream csv(fs::path(options.out) / "sweep.csv");
            samplesSweep(options, csv, tables);
        }
        std::ofstream(fs::path(options.out) / "tables.md") << tables.str();
        std::cout << tables.str();
        if (options.plots)
        {
            const std::string plot = std::string(CTOPPRM_PYTHON) + " " + CTOPPRM_PLOT_SCRIPT + " " + options.out;
            if (std::system(plot.c_str()) != 0)
            {
                std::cerr << "ctopprm_paper_tables: plotting failed: " << plot << "\n";
                return 1;
            }
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "ctopprm_paper_tables: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
