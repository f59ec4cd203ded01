#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace ctopprm::test
{
    /// A directory for \p name under the system's temporary one, this
    /// process's own: two runs of the suite at once (a Release and a
    /// sanitizer build, two clones on one machine) must not remove or read
    /// each other's files.
    inline std::filesystem::path testDirectory(const std::string &name)
    {
        return std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
    }
} // namespace ctopprm::test
