#include "cli/JsonWriter.h"

#include <nlohmann/json.hpp>

namespace ctopprm::cli
{
    std::string planResultJson(const scene::Scene &scene, const scene::Query &query, const PlanOptions &options,
                               const PlanResult &result)
    {
        nlohmann::json paths = nlohmann::json::array();
        for (const auto &p : result.paths)
        {
            nlohmann::json points = nlohmann::json::array();
            for (const auto &q : p.points)
                points.push_back({q.x(), q.y(), q.z()});
            paths.push_back({{"length", p.length}, {"gates", p.label}, {"states", p.states}, {"points", points}});
        }
        nlohmann::json properties = nlohmann::json::object();
        for (const auto &[name, value] : result.properties)
            properties[name] = value;
        const nlohmann::json doc{
            {"schema", "ctopprm-plan/1"},
            {"scene", {{"name", scene.name}, {"file", scene.file}}},
            {"query", {{"name", query.name}}},
            {"planner", result.planner},
            {"seed", options.seed},
            {"time_limit_s", options.timeLimit},
            {"status", result.status},
            {"solved", result.solved},
            {"planning_time_s", result.planningTime},
            {"paths", paths},
            {"planner_properties", properties},
        };
        return doc.dump(2) + "\n";
    }
} // namespace ctopprm::cli
