#pragma once

#include <stdexcept>
#include <string>

namespace ctopprm::scene
{
    /// A problem with a scene file. what() is one line:
    /// "FILE:LINE: KEY: MESSAGE" (LINE left out where unknown).
    class SceneError : public std::runtime_error
    {
    public:
        SceneError(const std::string &file, int line, const std::string &key, const std::string &message);

        const std::string &file() const { return file_; }
        /// 1-based line, 0 when unknown.
        int line() const { return line_; }
        /// The key path, e.g. "obstacles[3].radius".
        const std::string &key() const { return key_; }

    private:
        std::string file_;
        int line_;
        std::string key_;
    };
} // namespace ctopprm::scene
