#pragma once

#include <string>
#include <utility>
#include <vector>

namespace ctopprm::cli
{
    /// Writes each (path, content) through a temporary file in the path's
    /// folder, and renames them only once every one is written: either all
    /// paths are whole, or none is touched. Throws std::runtime_error naming
    /// the first path that cannot be written.
    void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>> &files);
} // namespace ctopprm::cli
