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
    void writeFileAtomically(const std::string &path, const std::string &content)
    {
        const auto target = std::filesystem::path(path);
        const auto folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
        std::string temp = (folder / ("." + target.filename().string() + ".XXXXXX")).string();
        const int fd = mkstemp(temp.data());
        if (fd < 0)
            throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
        std::size_t written = 0;
        while (written < content.size())
        {
            const auto n = ::write(fd, content.data() + written, content.size() - written);
            if (n <= 0)
            {
                const std::string reason = std::strerror(errno);
                ::close(fd);
                std::remove(temp.c_str());
                throw std::runtime_error(path + ": cannot write: " + reason);
            }
            written += static_cast<std::size_t>(n);
        }
        bool ok = ::fchmod(fd, 0644) == 0;
        ok = ::close(fd) == 0 && ok;
        if (!ok || std::rename(temp.c_str(), path.c_str()) != 0)
        {
            const std::string reason = std::strerror(errno);
            std::remove(temp.c_str());
            throw std::runtime_error(path + ": cannot write: " + reason);
        }
    }
} // namespace ctopprm::cli
