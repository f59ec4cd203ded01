#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <gtest/gtest.h>

#include <filesystem>

using namespace ctopprm::scene;

namespace
{
    std::string scenePath(const std::string &name)
    {
        return std::string(CTOPPRM_SCENES_DIR) + "/" + name + ".yaml";
    }

    const std::vector<std::string> windowsMaps{"0-2-0", "0-3-0", "1-2-0",   "1-2-1",
                                               "1-3-0", "1-3-1", "1s-2-1s", "1s-3-1s"};

    int wallsOf(const std::string &map)
    {
        int walls = 0;
        for (char c : {map.front(), map[map.size() / 2], map.back()})
            walls += c != '0';
        return walls;
    }
} // namespace

TEST(PaperScenes, EveryShippedSceneLoadsWithFreeQueries)
{
    int count = 0;
    for (const auto &entry : std::filesystem::directory_iterator(CTOPPRM_SCENES_DIR))
    {
        if (entry.path().extension() != ".yaml")
            continue;
        ++count;
        const auto scene = loadScene(entry.path().string());
        const CollisionWorld world(scene.obstacles);
        EXPECT_NO_THROW(checkQueries(scene, world)) << entry.path();
    }
    EXPECT_EQ(count, 10);
}

TEST(PaperScenes, WindowsAreFreeAndWallsAreSolid)
{
    for (const auto &map : windowsMaps)
    {
        const auto scene = loadScene(scenePath("windows-" + map));
        const CollisionWorld world(scene.obstacles);
        const double z = scene.planeHeight;
        const double r = scene.robotRadius;
        int classes = 1;
        std::map<char, int> perWall;
        for (const auto &g : scene.gates)
            ++perWall[g.name[0]];
        for (const auto &[wall, windows] : perWall)
            classes *= windows;
        EXPECT_EQ(classes, static_cast<int>(scene.classes.size())) << map;
        EXPECT_EQ(static_cast<int>(perWall.size()), wallsOf(map)) << map;
        for (const auto &g : scene.gates)
        {
            const Eigen::Vector3d centre(g.region.center().x(), g.region.center().y(), z);
            EXPECT_TRUE(world.sphereFree(centre, r)) << map << " window " << g.name;
            // Just outside the window, inside its wall.
            const Eigen::Vector3d beside(g.region.min.x() - 0.5, centre.y(), z);
            EXPECT_FALSE(world.sphereFree(beside, 0.01)) << map << " wall beside " << g.name;
            // Straight through the window: free; through the wall beside it: blocked.
            EXPECT_TRUE(world.capsuleFree(centre - Eigen::Vector3d(0, 2, 0), centre + Eigen::Vector3d(0, 2, 0), r));
            EXPECT_FALSE(world.capsuleFree(beside - Eigen::Vector3d(0, 2, 0), beside + Eigen::Vector3d(0, 2, 0), r));
        }
        // Free space between the walls.
        const auto &q = scene.defaultQuery();
        EXPECT_TRUE(world.sphereFree(q.start, r));
        EXPECT_TRUE(world.sphereFree(q.goal, r));
    }
}

TEST(PaperScenes, PolesAreThinSolidCylinders)
{
    const auto scene = loadScene(scenePath("poles"));
    EXPECT_EQ(scene.queries.size(), 3u);
    const CollisionWorld world(scene.obstacles);
    EXPECT_FALSE(world.sphereFree({0, 0, 1.3}, 0.05));
    EXPECT_FALSE(world.sphereFree({0.35, 0, 1.3}, 0.3)); // 0.25 from the pole's surface
    EXPECT_TRUE(world.sphereFree({0.45, 0, 1.3}, 0.3));
    EXPECT_FALSE(world.capsuleFree({-1, 0, 1.3}, {1, 0, 1.3}, 0.3));
}

TEST(PaperScenes, BuildingHasDoorsWallsAndFloors)
{
    const auto scene = loadScene(scenePath("building"));
    EXPECT_FALSE(scene.planar);
    EXPECT_EQ(scene.queries.size(), 3u);
    const CollisionWorld world(scene.obstacles);
    const double r = scene.robotRadius;
    // The middle floor is solid, its opening at x [-1.2, 1.2], y [-14.55, -12.15] is not.
    EXPECT_FALSE(world.sphereFree({0, 0, 3.0}, r));
    EXPECT_TRUE(world.capsuleFree({0, -13.35, 2.0}, {0, -13.35, 4.0}, r));
    EXPECT_FALSE(world.capsuleFree({0, 0, 2.0}, {0, 0, 4.0}, r));
    // The west wall's door at y [5.8, 8.2], z [0, 2.6].
    EXPECT_TRUE(world.capsuleFree({-11, 7, 1.2}, {-9, 7, 1.2}, r));
    EXPECT_FALSE(world.capsuleFree({-11, 0, 1.2}, {-9, 0, 1.2}, r));
    // The roof reaches the top of the volume: no way over the building.
    EXPECT_FALSE(world.sphereFree({0, 0, 6.0}, r));
    // The ground at z = 0 and the back plane at y = 20 are obstacles too.
    EXPECT_FALSE(world.sphereFree({-13, 0, 0.15}, r));
    EXPECT_TRUE(world.sphereFree({-13, 0, 0.25}, r));
    EXPECT_FALSE(world.sphereFree({0, 19.85, 1}, r));
}
