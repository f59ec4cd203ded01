#pragma once

/// \file
/// Reads the YAML scene format of docs/scene-format.md.

#include <ctopprm/scene/Scene.h>
#include <ctopprm/scene/SceneError.h>

#include <string>

namespace ctopprm::scene
{
    /// Loads the scene file at \p path; mesh files are resolved relative to it.
    /// Throws SceneError for any problem (unreadable file, malformed YAML, an
    /// unknown or missing key, a wrong type or value, a missing mesh, a start
    /// or goal outside the bounds).
    Scene loadScene(const std::string &path);

    /// Parses scene text; \p file names it in messages and \p baseDir resolves mesh files.
    Scene parseScene(const std::string &text, const std::string &file, const std::string &baseDir);
} // namespace ctopprm::scene
