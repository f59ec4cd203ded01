// libFuzzer target: the scene loader on arbitrary text. Any input may be
// refused (SceneError, std::invalid_argument); none may crash, hang, leak
// or trip a sanitizer. Loading is followed by the collision world and the
// query check, as `ctopprm check` does.

#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    try
    {
        // Meshes resolve against a folder with none: a mesh key is a refused file.
        const auto scene = ctopprm::scene::parseScene(text, "fuzz.yaml", "/nonexistent-ctopprm-fuzz");
        const ctopprm::scene::CollisionWorld world(scene.obstacles);
        ctopprm::scene::checkQueries(scene, world);
    }
    catch (const ctopprm::scene::SceneError &)
    {}
    catch (const std::invalid_argument &)
    {}
    return 0;
}
