// The ctopprm command line, run as a user runs it.

#include "RunCommand.h"
#include "TestDirectory.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
    using ctopprm::testing::Outcome;
    using ctopprm::testing::slurp;

    class CommandLine : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            dir_ = ctopprm::test::testDirectory(
                "ctopprm-cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
            fs::remove_all(dir_);
            fs::create_directories(dir_);
        }
        void TearDown() override { fs::remove_all(dir_); }

        Outcome run(const std::string &arguments) const
        {
            return ctopprm::testing::runCommand(std::string(CTOPPRM_CLI) + " " + arguments, dir_ / "stderr.txt");
        }

        fs::path write(const std::string &name, const std::string &text) const
        {
            std::ofstream(dir_ / name) << text;
            return dir_ / name;
        }

        static std::string scene(const std::string &name) { return std::string(CTOPPRM_SCENES_DIR) + "/" + name; }

        fs::path dir_;
    };

    const std::string tiny = R"(name: tiny
space: planar
plane_height: 1
bounds: {min: [0, 0, 0], max: [10, 6, 2]}
robot_radius: 0.2
resolution: 0.05
obstacles:
  - {type: box, min: [4, 2, 0], max: [6, 4, 2]}
  - {type: mesh, file: block.obj}
gates:
  - {name: N, min: [4, 4, 0], max: [6, 6, 2]}
  - {name: S, min: [4, 0, 0], max: [6, 2, 2]}
queries:
  - {name: q, start: [1, 3], goal: [9, 3], settings: {samples: 200}}
)";
    const std::string blockObj = "v 8 5 0\nv 9 5 0\nv 8 6 0\nv 8 5 2\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
} // namespace

TEST_F(CommandLine, PlansAWindowsMapAndWritesJsonAndAnSvgThatRenders)
{
    const auto json = dir_ / "out.json";
    const auto svg = dir_ / "out.svg";
    const auto r = run("plan " + scene("windows-1-3-1.yaml") + " --seed 3 --json " + json.string() + " --svg " +
                       svg.string() + " --draw-clusters");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("planner CTopPRM: Exact solution"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("gates A1 B2 C1"), std::string::npos) << r.out;
    const auto doc = nlohmann::json::parse(slurp(json));
    EXPECT_EQ(doc["schema"], "ctopprm-plan/1");
    EXPECT_EQ(doc["planner"], "CTopPRM");
    EXPECT_TRUE(doc["solved"].get<bool>());
    ASSERT_GE(doc["paths"].size(), 2u);
    for (const auto &p : doc["paths"])
    {
        EXPECT_EQ(p["gates"].size(), 3u);
        EXPECT_EQ(p["states"][0], nlohmann::json::array({-6.0, -13.0}));
        EXPECT_EQ(p["points"][0][2], 3.5);
    }
    EXPECT_TRUE(doc["planner_properties"].contains("clusters INTEGER"));

    const auto png = dir_ / "out.png";
    ASSERT_EQ(std::system(("rsvg-convert " + svg.string() + " -o " + png.string()).c_str()), 0);
    const auto bytes = slurp(png);
    ASSERT_GT(bytes.size(), 10000u);
    EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

TEST_F(CommandLine, DrawsA3DSceneWithItsElevationAndRunsOMPLPlanners)
{
    const auto svg = dir_ / "building.svg";
    const auto r = run("plan " + scene("building.yaml") + " --planner RRTConnect --time-limit 2 --svg " + svg.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("planner RRTConnect"), std::string::npos);
    const auto text = slurp(svg);
    EXPECT_NE(text.find("side (x-z)"), std::string::npos);
    EXPECT_EQ(std::system(("rsvg-convert " + svg.string() + " -o " + (dir_ / "b.png").string()).c_str()), 0);
}

TEST_F(CommandLine, ChecksASceneWithAMesh)
{
    write("block.obj", blockObj);
    const auto r = run("check " + write("tiny.yaml", tiny).string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("scene 'tiny' is valid"), std::string::npos);
    EXPECT_NE(r.out.find("obstacles: 2"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("gates: 2 N S"), std::string::npos) << r.out;
}

TEST_F(CommandLine, PlannerParametersFromTheCommandLine)
{
    write("block.obj", blockObj);
    const auto json = dir_ / "p.json";
    const auto r = run("plan " + write("tiny.yaml", tiny).string() + " --set kappa_s=1.2 --set samples=1.5e2 --json " +
                       json.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(json))["planner_properties"]["roadmap vertices INTEGER"], "150");
}

TEST_F(CommandLine, WritesEveryOutputOrNone)
{
    write("block.obj", blockObj);
    const auto json = write("kept.json", "old");
    const auto r = run("plan " + write("tiny.yaml", tiny).string() + " --json " + json.string() +
                       " --svg /nonexistent-folder/x.svg");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("/nonexistent-folder/x.svg: cannot write"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(slurp(json), "old") << "the JSON was replaced although the SVG could not be written";
    for (const auto &entry : fs::directory_iterator(dir_))
        EXPECT_NE(entry.path().filename().string().rfind(".kept.json.", 0), 0u) << "temporary left: " << entry.path();

    const auto html = run("plan " + (dir_ / "tiny.yaml").string() + " --json " + json.string() +
                          " --html /nonexistent-folder/x.html");
    EXPECT_EQ(html.status, 2);
    EXPECT_NE(html.err.find("/nonexistent-folder/x.html: cannot write"), std::string::npos) << html.err;
    EXPECT_EQ(std::count(html.err.begin(), html.err.end(), '\n'), 1) << html.err;
    EXPECT_EQ(slurp(json), "old") << "the JSON was replaced although the page could not be written";
}

TEST_F(CommandLine, BadInputGetsOneLineExitTwoAndNoOutputFile)
{
    write("block.obj", blockObj);
    write("nan.obj", "v 8 5 0\nv nan 5 0\nv 8 6 0\nf 1 2 3\n");
    int variants = 0;
    auto variant = [&](const std::string &from, const std::string &to) {
        std::string text = tiny;
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return write("bad" + std::to_string(++variants) + ".yaml", text.replace(at, from.size(), to)).string();
    };
    struct Case
    {
        std::string arguments;
        std::string expected;
    };
    const std::string good = write("tiny.yaml", tiny).string();
    const std::vector<Case> cases{
        {"plan " + variant("robot_radius: 0.2", "robot_radius: [0.2"), "malformed YAML"},
        {"plan " + variant("resolution: 0.05", "resolution: 0.05\nspeed: 3"), "bad2.yaml:7: speed: unknown key"},
        {"plan " + variant("robot_radius: 0.2\n", ""), "missing key 'robot_radius'"},
        {"plan " + variant("plane_height: 1", "plane_height: high"), "bad4.yaml:3: plane_height: expected a number"},
        {"plan " + variant("resolution: 0.05", "resolution: -1"), "bad5.yaml:6: resolution: must be positive, got -1"},
        {"plan " + variant("resolution: 0.05", "resolution: nan"), "resolution: expected a number, got 'nan'"},
        {"plan " + variant("max: [10, 6, 2]", "max: [10, 0, 2]"), "bounds: empty bounds along y"},
        {"plan " + variant("file: block.obj", "file: gone.obj"), "obstacles[1].file: cannot read mesh file"},
        {"plan " + variant("start: [1, 3]", "start: [-1, 3]"),
         "bad9.yaml:14: queries[0].start: outside the scene bounds"},
        {"plan " + variant("start: [1, 3]", "start: [5, 3]"), "bad10.yaml:14: queries[0].start: query 'q': the robot"},
        {"plan " + good + " --query nowhere", "has no query 'nowhere' (it has: q)"},
        {"plan " + good + " --planner Magic", "unknown planner 'Magic'"},
        {"plan " + good + " --set warp=9", "planner CTopPRM has no setting 'warp'"},
        {"plan " + good + " --set neighbours=7.9", "--set: setting neighbours: '7.9' is not a whole number"},
        {"plan " + good + " --set samples=500abc", "--set: setting samples: '500abc' is not a number"},
        {"plan " + good + " --set seed=-1", "--set: setting seed: -1 is outside [0, 4294967295]"},
        {"plan " + good + " --set samples=1e10", "--set: setting samples: 1e+10 is outside [3, 1e+07]"},
        {"plan " + good + " --set samples=0", "--set: setting samples: 0 is outside [3, 1e+07]"},
        {"plan " + good + " --set kappa_s=nan", "--set: setting kappa_s: 'nan' is not a number"},
        {"plan " + good + " --set kappa_s=inf", "--set: setting kappa_s: 'inf' is not a number"},
        {"plan " + good + " --set uvd_resolution=1e-7",
         "CTopPRM::solve: uvd_resolution 1e-07 is below the space's extent"},
        {"plan " + good + " --time-limit -1", "--time-limit: must be a number of seconds in (0, 31536000], got -1"},
        {"plan " + good + " --time-limit inf", "--time-limit: must be a number of seconds in (0, 31536000], got inf"},
        {"plan " + good + " --time-limit 1e300", "--time-limit: must be a number of seconds in (0, 31536000]"},
        {"plan " + good + " --query ''", "--query: must not be empty"},
        {"plan " + variant("file: block.obj", "file: nan.obj"),
         "obstacles[1].file: vertex 2 of the mesh is not finite after scale, rotation and translation"},
        {"plan " + variant("file: block.obj}", "file: block.obj, scale: 1e308}"),
         "obstacles[1].file: vertex 1 of the mesh is not finite"},
        {"plan " + variant("max: [10, 6, 2]", "max: [1e308, 6, 2]"),
         "bounds: the bounds' diagonal is not a finite number of metres"},
        {"plan " + variant("name: tiny", "name: t\xff"
                                         "ny"),
         "name: is not valid UTF-8"},
        {"plan " + variant("name: tiny", "name: tiny\ndescription: {a: 1}"), "description: expected a single value"},
        {"plan " + (dir_ / "none.yaml").string(), "none.yaml: no such scene file"},
        {"plan " + good + " --motion-validator sloppy", "motion-validator"},
        {"plan", "scene is required"},
    };
    for (const auto &c : cases)
    {
        const auto json = dir_ / "out.json";
        const auto svg = dir_ / "out.svg";
        const auto r = run(c.arguments + " --json " + json.string() + " --svg " + svg.string());
        EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.err;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.arguments << "\ngot: " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(json)) << c.arguments;
        EXPECT_FALSE(fs::exists(svg)) << c.arguments;
        for (const auto &entry : fs::directory_iterator(dir_))
            EXPECT_NE(entry.path().filename().string().rfind(".out.", 0), 0u) << "temporary left: " << entry.path();
    }
}
