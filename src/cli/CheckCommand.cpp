#include "cli/CheckCommand.h"

#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

namespace ctopprm::cli
{
    void runCheck(const std::string &scenePath, std::ostream &out)
    {
        const auto scene = scene::loadScene(scenePath);
        const scene::CollisionWorld world(scene.obstacles);
        scene::checkQueries(scene, world);
        const auto &b = scene.bounds;
        out << scene.file << ": scene '" << scene.name << "' is valid\n"
            << "  space: " << (scene.planar ? "planar at z = " + std::to_string(scene.planeHeight) : "3d") << "\n"
            << "  bounds: [" << b.min.x() << ", " << b.max.x() << "] x [" << b.min.y() << ", " << b.max.y() << "] x ["
            << b.min.z() << ", " << b.max.z() << "]\n"
            << "  robot radius: " << scene.robotRadius << ", resolution: " << scene.resolution
            << ", motion validator: " << scene::motionCheckName(scene.motionCheck) << "\n"
            << "  obstacles: " << world.obstacleCount() << "\n"
            << "  gates: " << scene.gates.size();
        for (const auto &g : scene.gates)
            out << " " << g.name;
        out << "\n  queries: " << scene.queries.size() << "\n";
        for (const auto &q : scene.queries)
            out << "    " << q.name << ": (" << q.start.transpose() << ") -> (" << q.goal.transpose() << ")\n";
        for (std::size_t i = 0; i < scene.classes.size(); ++i)
            out << "  class pi_" << i + 1 << ": " << scene.classes[i] << "\n";
    }
} // namespace ctopprm::cli
