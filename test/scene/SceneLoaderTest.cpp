#include <ctopprm/scene/SceneLoader.h>

#include "TestDirectory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace ctopprm::scene;

namespace
{
    const std::string valid = R"(name: tiny
space: 3d
bounds: {min: [0, 0, 0], max: [10, 10, 5]}
robot_radius: 0.2
resolution: 0.05
motion_validator: discrete
settings: {samples: 200, kappa_s: 1.3}
obstacles:
  - {type: box, min: [4, 0, 0], max: [6, 4, 5]}
  - {type: box, center: [2, 8, 1], size: [1, 1, 2], rotation: [0, 0, 45]}
  - {type: cylinder, center: [8, 8], radius: 0.5, z: [0, 3]}
  - {type: sphere, center: [8, 2, 2], radius: 1}
  - type: wall
    axis: x
    thickness: [0, 0.2]
    y: [0, 10]
    z: [0, 5]
    holes:
      - {gate: W, y: [4, 6], z: [1, 3]}
gates:
  - {name: G, min: [4, 4, 0], max: [6, 10, 5]}
queries:
  - {name: across, start: [1, 5, 1], goal: [9, 5, 1], settings: {kappa_p: 2.5}}
  - {name: second, start: [1, 1, 1], goal: [9, 9, 4]}
)";

    /// The one-line message of loading \p text, or "" when it loads.
    std::string error(const std::string &text)
    {
        try
        {
            parseScene(text, "scene.yaml", ".");
        }
        catch (const SceneError &e)
        {
            return e.what();
        }
        return "";
    }

    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    }
} // namespace

TEST(SceneLoader, ReadsEveryKindOfObstacleGateAndQuery)
{
    const Scene s = parseScene(valid, "scene.yaml", ".");
    EXPECT_EQ(s.name, "tiny");
    EXPECT_FALSE(s.planar);
    EXPECT_EQ(s.motionCheck, MotionCheck::Discrete);
    EXPECT_DOUBLE_EQ(s.resolution, 0.05);
    // 4 listed + the wall: a 10 x 5 slab with one hole is 4 boxes around it.
    EXPECT_EQ(s.obstacles.size(), 4u + 4u);
    ASSERT_EQ(s.gates.size(), 2u);
    EXPECT_EQ(s.gates[0].name, "W");
    EXPECT_TRUE(s.gates[0].region.contains({0.1, 5, 2}));
    EXPECT_EQ(s.gates[1].name, "G");
    ASSERT_EQ(s.queries.size(), 2u);
    EXPECT_EQ(s.query("across").goal, Eigen::Vector3d(9, 5, 1));
    using ctopprm::NamedSettings;
    EXPECT_EQ(s.query("across").settings, (NamedSettings{{"samples", "200"}, {"kappa_s", "1.3"}, {"kappa_p", "2.5"}}));
    EXPECT_EQ(s.query("second").settings, (NamedSettings{{"samples", "200"}, {"kappa_s", "1.3"}}));
    EXPECT_THROW(s.query("third"), std::invalid_argument);
}

TEST(SceneLoader, KeepsEveryPlannersSettingsAsWritten)
{
    // A blocking-spheres setting beside CTopPRM's, and a value no 6-digit stream keeps.
    const Scene s =
        parseScene(replaced(valid, "kappa_p: 2.5", "max_paths: 12, kappa_p: 3.14159265358979"), "scene.yaml", ".");
    EXPECT_EQ(s.query("across").settings,
              (ctopprm::NamedSettings{
                  {"samples", "200"}, {"kappa_s", "1.3"}, {"max_paths", "12"}, {"kappa_p", "3.14159265358979"}}));
}

TEST(SceneLoader, PlanarScenesTakeTwoCoordinatesAtThePlaneHeight)
{
    const Scene s = parseScene(R"(name: flat
space: planar
plane_height: 1.5
bounds: {min: [0, 0, 0], max: [4, 4, 3]}
robot_radius: 0.1
queries:
  - {name: q, start: [1, 1], goal: [3, 3]}
)",
                               "flat.yaml", ".");
    EXPECT_TRUE(s.planar);
    EXPECT_EQ(s.dimension(), 2u);
    EXPECT_EQ(s.defaultQuery().start, Eigen::Vector3d(1, 1, 1.5));
}

TEST(SceneLoader, EachBadInputNamesFileLineKeyAndProblem)
{
    struct Case
    {
        std::string text;
        std::string expected;
    };
    const std::vector<Case> cases{
        {"name: [unclosed\n", "malformed YAML"},
        {replaced(valid, "robot_radius: 0.2", "robot_radius: 0.2\ncolour: red"), "scene.yaml:5: colour: unknown key"},
        {replaced(valid, "name: tiny\n", ""), "scene.yaml:1: missing key 'name'"},
        {replaced(valid, "robot_radius: 0.2", "robot_radius: wide"),
         "scene.yaml:4: robot_radius: expected a number, got 'wide'"},
        {replaced(valid, "robot_radius: 0.2", "robot_radius: -0.2"),
         "scene.yaml:4: robot_radius: must not be negative, got -0.2"},
        {replaced(valid, "radius: 0.5", "radius: .nan"),
         "scene.yaml:11: obstacles[2].radius: expected a number, got '.nan'"},
        {replaced(valid, "max: [10, 10, 5]", "max: [0, 10, 5]"),
         "scene.yaml:3: bounds: empty bounds along x: min must be below max"},
        {replaced(valid, "[1, 5, 1], goal", "[1, 5, 9], goal"),
         "scene.yaml:23: queries[0].start: outside the scene bounds"},
        {replaced(valid, "[9, 9, 4]", "[9, 9]"), "scene.yaml:24: queries[1].goal: expected 3 numbers, got 2"},
        {replaced(valid, "type: sphere", "type: cone"), "obstacles[3].type: unknown obstacle type 'cone'"},
        {replaced(valid, "kappa_p: 2.5", "kappa_p: 0.5"),
         "scene.yaml:23: queries[0].settings.kappa_p: setting kappa_p: 0.5 is outside [1, 100]"},
        {replaced(valid, "kappa_p: 2.5", "kappa: 2.5"), "queries[0].settings.kappa: unknown setting 'kappa'"},
        {replaced(valid, "kappa_p: 2.5", "kappa_p: 2.5abc"),
         "scene.yaml:23: queries[0].settings.kappa_p: setting kappa_p: '2.5abc' is not a number"},
        {replaced(valid, "kappa_p: 2.5", "max_clusters: 3, min_clusters: 5"),
         "scene.yaml:23: queries[0].settings: setting min_clusters: 5 is above max_clusters 3"},
        {replaced(valid, "kappa_p: 2.5", "splice: 2"),
         "scene.yaml:23: queries[0].settings.splice: setting splice: 2 is outside [0, 1]"},
        {replaced(valid, "space: 3d", "space: 4d"), "scene.yaml:2: space: expected planar or 3d, got '4d'"},
        {replaced(valid, "motion_validator: discrete", "motion_validator: exact"),
         "motion_validator: expected swept_sphere, discrete or discrete_uninflated, got 'exact'"},
        {replaced(valid, "{name: G,", "{name: W,"), "gates[0].name: a gate named 'W' already exists"},
        {replaced(valid, "name: second", "name: across"), "queries[1].name: a query named 'across' already exists"},
        {replaced(valid, "size: [1, 1, 2]", "size: [1, 0, 2]"), "obstacles[1].size: every size must be positive"},
        {replaced(valid, "bounds: {min: [0, 0, 0], max: [10, 10, 5]}", "bounds: 7"),
         "scene.yaml:3: bounds: expected a map"},
        {replaced(valid, "max: [10, 10, 5]", "max: [1e308, 10, 5]"),
         "scene.yaml:3: bounds: the bounds' diagonal is not a finite number of metres"},
        {replaced(valid, "max: [10, 10, 5]", "max: [1e5, 10, 5]"),
         "scene.yaml:5: resolution: the bounds' diagonal (100000.000625 m) is more than 10^6 times the resolution "
         "(0.05 m)"},
        {replaced(valid, "name: tiny",
                  "name: t\xff"
                  "ny"),
         "scene.yaml:1: name: is not valid UTF-8"},
        {replaced(valid, "name: tiny", "name: tiny\ndescription: {a: 1}"),
         "scene.yaml:2: description: expected a single value"},
    };
    for (const auto &c : cases)
    {
        const auto message = error(c.text);
        EXPECT_NE(message.find(c.expected), std::string::npos) << "got: " << message << "\nwanted: " << c.expected;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(SceneLoader, ReadsMeshesRelativeToTheSceneFile)
{
    const auto dir = ctopprm::test::testDirectory("ctopprm-scene-loader-test");
    std::filesystem::create_directories(dir / "meshes");
    std::ofstream(dir / "meshes" / "tri.obj")
        << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
    std::ofstream(dir / "meshes" / "tri.stl") << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                                 "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    const std::string text = R"(name: meshes
space: 3d
bounds: {min: [-5, -5, -5], max: [5, 5, 5]}
robot_radius: 0.1
obstacles:
  - {type: mesh, file: meshes/tri.obj, scale: 2, translation: [1, 0, 0]}
  - {type: mesh, file: meshes/tri.stl}
queries:
  - {name: q, start: [-4, -4, -4], goal: [4, 4, 4]}
)";
    std::ofstream(dir / "scene.yaml") << text;
    const Scene s = loadScene((dir / "scene.yaml").string());
    ASSERT_EQ(s.obstacles.size(), 2u);
    const auto &obj = std::get<Mesh>(s.obstacles[0]);
    EXPECT_EQ(obj.triangles.size(), 4u);
    for (const auto &v : obj.vertices)
        EXPECT_GE(v.x(), 1.0);
    EXPECT_EQ(std::get<Mesh>(s.obstacles[1]).triangles.size(), 1u);

    std::ofstream(dir / "missing.yaml") << replaced(text, "meshes/tri.stl", "meshes/none.stl");
    try
    {
        loadScene((dir / "missing.yaml").string());
        ADD_FAILURE() << "a missing mesh loaded";
    }
    catch (const SceneError &e)
    {
        EXPECT_NE(std::string(e.what()).find("missing.yaml:7: obstacles[1].file: cannot read mesh file"),
                  std::string::npos)
            << e.what();
    }
    std::ofstream(dir / "broken.yaml") << replaced(text, "meshes/tri.stl", "scene.yaml");
    EXPECT_THROW(loadScene((dir / "broken.yaml").string()), SceneError);
    std::filesystem::remove_all(dir);
}

// Found by the mesh-loader fuzzer: an OFF file with NUL bytes in a vertex
// line made Assimp abort in a post-processing step; its data-structure
// validation now refuses the file first.
TEST(SceneLoader, RefusesAMalformedMeshFileInOneLine)
{
    const auto dir = ctopprm::test::testDirectory("ctopprm-malformed-mesh-test");
    std::filesystem::create_directories(dir);
    {
        std::ofstream off(dir / "bad.off", std::ios::binary);
        off << "OFF\n4 4 6\n0 0 0\n"
            << std::string(28, '\0') << "1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n";
    }
    std::ofstream(dir / "scene.yaml") << R"(name: bad mesh
space: 3d
bounds: {min: [-5, -5, -5], max: [5, 5, 5]}
robot_radius: 0.1
obstacles:
  - {type: mesh, file: bad.off}
queries:
  - {name: q, start: [-4, -4, -4], goal: [4, 4, 4]}
)";
    try
    {
        loadScene((dir / "scene.yaml").string());
        ADD_FAILURE() << "a malformed mesh loaded";
    }
    catch (const SceneError &e)
    {
        const std::string message = e.what();
        EXPECT_NE(message.find("scene.yaml:6: obstacles[0].file: cannot load mesh file"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    std::filesystem::remove_all(dir);
}

TEST(SceneLoader, NamesAMissingSceneFile)
{
    try
    {
        loadScene("/nonexistent/scene.yaml");
        ADD_FAILURE();
    }
    catch (const SceneError &e)
    {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/scene.yaml: no such scene file");
    }
}
