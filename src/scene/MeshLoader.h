#pragma once

#include <ctopprm/scene/Scene.h>

#include <string>

namespace ctopprm::scene
{
    /// Reads the triangles of an OBJ, STL, PLY (or any format Assimp reads)
    /// file. Throws std::runtime_error with Assimp's reason when the file is
    /// missing, unreadable or holds no triangle.
    Mesh loadMesh(const std::string &path);
} // namespace ctopprm::scene
