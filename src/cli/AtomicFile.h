#pragma once

#include <string>

namespace ctopprm::cli
{
    /// Writes \p content to \p path through a temporary file in the same
    /// folder and a rename, so \p path is either absent, as before, or whole.
    /// Throws std::runtime_error naming the path when it cannot be written.
    void writeFileAtomically(const std::string &path, const std::string &content);
} // namespace ctopprm::cli
