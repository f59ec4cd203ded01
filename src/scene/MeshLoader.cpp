#include "scene/MeshLoader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <fstream>
#include <stdexcept>

namespace ctopprm::scene
{
    Mesh loadMesh(const std::string &path)
    {
        if (!std::ifstream(path).good())
            throw std::runtime_error("cannot read mesh file '" + path + "'");
        Assimp::Importer importer;
        const aiScene *scene =
            importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                        aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
        if (scene == nullptr)
            throw std::runtime_error("cannot load mesh file '" + path + "': " + importer.GetErrorString());
        Mesh mesh;
        mesh.file = path;
        for (unsigned int m = 0; m < scene->mNumMeshes; ++m)
        {
            const aiMesh *part = scene->mMeshes[m];
            const int offset = static_cast<int>(mesh.vertices.size());
            for (unsigned int v = 0; v < part->mNumVertices; ++v)
                mesh.vertices.emplace_back(part->mVertices[v].x, part->mVertices[v].y, part->mVertices[v].z);
            for (unsigned int f = 0; f < part->mNumFaces; ++f)
            {
                const aiFace &face = part->mFaces[f];
                if (face.mNumIndices == 3)
                    mesh.triangles.push_back({offset + static_cast<int>(face.mIndices[0]),
                                              offset + static_cast<int>(face.mIndices[1]),
                                              offset + static_cast<int>(face.mIndices[2])});
            }
        }
        if (mesh.triangles.empty())
            throw std::runtime_error("mesh file '" + path + "' holds no triangle");
        return mesh;
    }
} // namespace ctopprm::scene
