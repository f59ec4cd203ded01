#pragma once

// Running a program as a user does, for the command-line tests.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace ctopprm::testing
{
    struct Outcome
    {
        int status;
        std::string out;
        std::string err;
    };

    inline std::string slurp(const std::filesystem::path &p)
    {
        std::ifstream in(p, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    /// Runs \p command with no input, its standard error kept in \p errFile.
    inline Outcome runCommand(const std::string &command, const std::filesystem::path &errFile)
    {
        FILE *pipe = popen((command + " 2>" + errFile.string() + " </dev/null").c_str(), "r");
        std::string out;
        std::array<char, 4096> buffer{};
        while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe))
            out.append(buffer.data(), n);
        const int status = pclose(pipe);
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, slurp(errFile)};
    }
} // namespace ctopprm::testing
