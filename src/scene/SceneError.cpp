#include <ctopprm/scene/SceneError.h>

namespace ctopprm::scene
{
    namespace
    {
        std::string format(const std::string &file, int line, const std::string &key, const std::string &message)
        {
            std::string text = file;
            if (line > 0)
                text += ":" + std::to_string(line);
            text += ": ";
            if (!key.empty())
                text += key + ": ";
            return text + message;
        }
    } // namespace

    SceneError::SceneError(const std::string &file, int line, const std::string &key, const std::string &message)
        : std::runtime_error(format(file, line, key, message)), file_(file), line_(line), key_(key)
    {}
} // namespace ctopprm::scene
