#pragma once

#include "cli/PlanCommand.h"

#include <string>

namespace ctopprm::cli
{
    /// The plan result in the schema of docs/command-line.md ("ctopprm-plan/1").
    std::string planResultJson(const scene::Scene &scene, const scene::Query &query, const PlanOptions &options,
                               const PlanResult &result);
} // namespace ctopprm::cli
