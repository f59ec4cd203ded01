#include "cli/PlanCommand.h"

#include "cli/AtomicFile.h"
#include "cli/HtmlWriter.h"
#include "cli/JsonWriter.h"
#include "cli/RoadmapOverlay.h"
#include "cli/SvgWriter.h"

#include <ctopprm/PlannerRegistry.h>
#include <ctopprm/scene/GateLabeller.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <ompl/base/PlannerData.h>
#include <ompl/util/RandomNumbers.h>

#include <iomanip>
#include <optional>
#include <stdexcept>

namespace ctopprm::cli
{
    namespace
    {
        NamedSettings parseOverrides(const std::vector<std::string> &overrides)
        {
            NamedSettings named;
            for (const auto &item : overrides)
            {
                const auto eq = item.find('=');
                if (eq == std::string::npos || eq == 0)
                    throw std::invalid_argument("--set: expected NAME=VALUE, got '" + item + "'");
                named.emplace_back(item.substr(0, eq), item.substr(eq + 1));
            }
            return named;
        }

        void applyParameters(ompl::base::Planner &planner, const scene::Query &query, unsigned int seed,
                             const std::vector<std::string> &overrides)
        {
            const auto named = parseOverrides(overrides);
            applySettings(planner, query.settings, OtherSettings::skip);
            applySettings(planner, {{"seed", std::to_string(seed)}}, OtherSettings::skip);
            try
            {
                applySettings(planner, named, OtherSettings::refuse);
            }
            catch (const std::invalid_argument &e)
            {
                throw std::invalid_argument(std::string("--set: ") + e.what());
            }
        }
    } // namespace

    PlannedPath plannedPath(const ompl::geometric::PathGeometric &path, const scene::Scene &scene,
                            const scene::RobotPosition &position)
    {
        PlannedPath p;
        p.length = path.length();
        p.label = scene::gateLabel(path, position, scene.gates);
        const unsigned int dim = scene.dimension();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const auto *s = path.getState(static_cast<unsigned int>(i));
            p.points.push_back(position(s));
            std::vector<double> values;
            path.getSpaceInformation()->getStateSpace()->copyToReals(values, s);
            values.resize(dim);
            p.states.push_back(std::move(values));
        }
        return p;
    }

    int runPlan(const PlanOptions &options, std::ostream &out)
    {
        // OMPL's timed termination condition overflows far below inf (1e300 s stops at once).
        if (!(options.timeLimit > 0.0) || !(options.timeLimit <= maxTimeLimit))
            throw std::invalid_argument("--time-limit: must be a number of seconds in (0, " +
                                        formatNumber(maxTimeLimit) + "], got " + formatNumber(options.timeLimit));
        if (options.query && options.query->empty())
            throw std::invalid_argument("--query: must not be empty");
        const scene::Scene scene = scene::loadScene(options.scenePath);
        // Read before planning: a missing three.js is bad input, found at once.
        const std::optional<ThreeJs> three = options.htmlPath.empty() ? std::nullopt : std::optional(loadThreeJs());
        const scene::Query &query = options.query ? scene.query(*options.query) : scene.defaultQuery();
        // The first RNG of the process takes this seed; CTopPRM also gets it as its own.
        ompl::RNG::setSeed(options.seed);
        auto setup = scene::makeSimpleSetup(scene, query, options.motionCheck.value_or(scene.motionCheck));
        auto planner = makePlanner(options.planner, setup->getSpaceInformation());
        applyParameters(*planner, query, options.seed, options.overrides);
        setup->setPlanner(planner);
        setup->setup();

        const auto status = setup->solve(ompl::base::timedPlannerTerminationCondition(options.timeLimit));
        PlanResult result;
        result.planner = planner->getName();
        result.status = status.asString();
        result.solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
        result.planningTime = setup->getLastPlanComputationTime();
        const scene::RobotPosition position = scene.robotPosition();
        if (result.solved)
            for (const auto &solution : setup->getProblemDefinition()->getSolutions())
                if (!solution.approximate_)
                    result.paths.push_back(plannedPath(
                        *std::static_pointer_cast<ompl::geometric::PathGeometric>(solution.path_), scene, position));
        ompl::base::PlannerData data(setup->getSpaceInformation());
        planner->getPlannerData(data);
        for (const auto &[name, value] : data.properties)
            result.properties.emplace_back(name, value);

        out << "scene " << scene.name << ", query " << query.name << ", planner " << result.planner << ": "
            << result.status << " in " << std::fixed << std::setprecision(1) << 1000.0 * result.planningTime << " ms, "
            << result.paths.size() << " path" << (result.paths.size() == 1 ? "" : "s") << "\n";
        for (std::size_t i = 0; i < result.paths.size(); ++i)
            out << "  path " << i + 1 << ": length " << std::setprecision(3) << result.paths[i].length << " m, gates "
                << scene::labelText(result.paths[i].label) << "\n";

        // Every output is rendered first and written together: a run writes all or none.
        std::vector<std::pair<std::string, std::string>> outputs;
        if (!options.jsonPath.empty())
            outputs.emplace_back(options.jsonPath, planResultJson(scene, query, options, result));
        const bool needOverlay = three || (!options.svgPath.empty() && options.layers.needPlannerData());
        const RoadmapOverlay overlay = needOverlay ? roadmapOverlay(data, position) : RoadmapOverlay{};
        if (!options.svgPath.empty())
            outputs.emplace_back(options.svgPath, renderSvg(scene, query, result.paths, overlay, options.layers));
        if (three)
            outputs.emplace_back(options.htmlPath, renderHtml(scene, query, result.paths, overlay, *three));
        writeFilesAtomically(outputs);
        return result.solved ? 0 : 1;
    }
} // namespace ctopprm::cli
