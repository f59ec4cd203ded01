#pragma once

#include <ostream>
#include <string>

namespace ctopprm::cli
{
    /// Loads and validates a scene (every query's start and goal free) and
    /// prints its summary. Throws scene::SceneError when it is not valid.
    void runCheck(const std::string &scenePath, std::ostream &out);
} // namespace ctopprm::cli
