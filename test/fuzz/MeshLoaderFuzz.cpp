// libFuzzer target: the mesh loader on arbitrary bytes. The first byte picks
// the file's format (the extension Assimp reads it by), the rest is the
// file; a scene holding that mesh is then loaded, given its collision world
// and its query checked, as `ctopprm check` does. Any input may be refused
// (SceneError); none may crash, hang, leak or trip a sanitizer.
//
// OFF and PLY are left out: Assimp allocates the element counts their
// headers claim before reading any, which a normal build refuses as
// std::bad_alloc ("cannot load mesh file ...: std::bad_alloc") but ASan
// reports as out of memory. What ctopprm does with a mesh does not depend
// on its format.

#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/SceneError.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace
{
    /// One folder per process, so that parallel fuzzing jobs do not share
    /// files, removed when the process ends (each run left one behind).
    class Folder
    {
    public:
        Folder() : path_(std::filesystem::temp_directory_path() / ("ctopprm-mesh-fuzz-" + std::to_string(::getpid())))
        {
            std::filesystem::create_directories(path_);
        }
        ~Folder()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }
        Folder(const Folder &) = delete;
        Folder &operator=(const Folder &) = delete;

        const std::filesystem::path &path() const { return path_; }

    private:
        std::filesystem::path path_;
    };

    const std::filesystem::path &folder()
    {
        static const Folder folder;
        return folder.path();
    }
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size == 0)
        return 0;
    static const std::array<const char *, 3> extensions{"obj", "stl", "3ds"};
    const std::string meshName = std::string("mesh.") + extensions[data[0] % extensions.size()];
    {
        std::ofstream mesh(folder() / meshName, std::ios::binary | std::ios::trunc);
        mesh.write(reinterpret_cast<const char *>(data + 1), static_cast<std::streamsize>(size - 1));
    }
    const std::string scene = "name: fuzz\nspace: 3d\nbounds: {min: [-5, -5, -5], max: [5, 5, 5]}\n"
                              "robot_radius: 0.1\nobstacles:\n  - {type: mesh, file: " +
                              meshName +
                              ", scale: 0.5}\nqueries:\n  - {name: q, start: [-4, -4, -4], goal: [4, 4, 4]}\n";
    try
    {
        const auto parsed = ctopprm::scene::parseScene(scene, "fuzz.yaml", folder().string());
        const ctopprm::scene::CollisionWorld world(parsed.obstacles);
        ctopprm::scene::checkQueries(parsed, world);
    }
    catch (const ctopprm::scene::SceneError &)
    {}
    catch (const std::invalid_argument &)
    {}
    return 0;
}
