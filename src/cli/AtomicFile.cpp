#include "cli/AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace ctopprm::cli
{
    namespace
    {
        /// \p content in a new temporary file beside \p path; its name, or an error naming \p path.
        std::string stage(const std::string &path, const std::string &content)
        {
            const auto target = std::filesystem::path(path);
            const auto folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
            std::string temp = (folder / ("." + target.filename().string() + ".XXXXXX")).string();
            const int fd = mkstemp(temp.data());
            if (fd < 0)
                throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
            std::size_t written = 0;
            bool ok = true;
            while (ok && written < content.size())
            {
                const auto n = ::write(fd, content.data() + written, content.size() - written);
                ok = n > 0;
                written += ok ? static_cast<std::size_t>(n) : 0;
            }
            ok = ok && ::fchmod(fd, 0644) == 0;
            const std::string reason = std::strerror(errno);
            ok = ::close(fd) == 0 && ok;
            if (!ok)
            {
                std::remove(temp.c_str());
                throw std::runtime_error(path + ": cannot write: " + reason);
            }
            return temp;
        }
    } // namespace

    void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>> &files)
    {
        std::vector<std::string> temps;
        auto discard = [&temps](std::size_t from) {
            for (std::size_t i = from; i < temps.size(); ++i)
                std::remove(temps[i].c_str());
        };
        try
        {
            for (const auto &[path, content] : files)
                temps.push_back(stage(path, content));
        }
        catch (const std::runtime_error &)
        {
            discard(0);
            throw;
        }
        for (std::size_t i = 0; i < files.size(); ++i)
            if (std::rename(temps[i].c_str(), files[i].first.c_str()) != 0)
            {
                const std::string reason = std::strerror(errno);
                discard(i);
                throw std::runtime_error(files[i].first + ": cannot write: " + reason);
            }
    }
} // namespace ctopprm::cli
