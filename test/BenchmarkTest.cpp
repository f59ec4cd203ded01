// CTopPRM in OMPL's own benchmarking tool, next to PRM, on a paper scene:
// the log must be one that Debian's ompl_benchmark_statistics turns into
// the SQLite database Planner Arena reads.

#include "TestDirectory.h"

#include <ctopprm/CTopPRM.h>
#include <ctopprm/PlannerRegistry.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST(Benchmark, CTopPRMNextToPRMInOMPLsBenchmarkMakesAPlannerArenaDatabase)
{
    const auto scene = ctopprm::scene::loadScene(std::string(CTOPPRM_SCENES_DIR) + "/windows-0-2-0.yaml");
    auto ss = ctopprm::scene::makeSimpleSetup(scene, scene.defaultQuery());
    ompl::tools::Benchmark benchmark(*ss, "windows-0-2-0");
    auto ctopprm = std::make_shared<ctopprm::CTopPRM>(ss->getSpaceInformation());
    ctopprm::applySettings(*ctopprm, scene.defaultQuery().settings, ctopprm::OtherSettings::skip);
    benchmark.addPlanner(ctopprm);
    benchmark.addPlanner(std::make_shared<ompl::geometric::PRM>(ss->getSpaceInformation()));
    // No console copy: OMPL would leave a .console file in the working directory.
    ompl::tools::Benchmark::Request request(0.5, 4096.0, 2, 0.05, false, false, false);
    benchmark.benchmark(request);

    const auto dir = ctopprm::test::testDirectory("ctopprm-benchmark-test");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto log = dir / "windows.log";
    ASSERT_TRUE(benchmark.saveResultsToFile(log.string().c_str()));
    std::ostringstream text;
    text << std::ifstream(log).rdbuf();
    EXPECT_NE(text.str().find("geometric_CTopPRM"), std::string::npos);
    EXPECT_NE(text.str().find("distinct paths INTEGER"), std::string::npos);

    const auto db = dir / "windows.db";
    const std::string convert = "ompl_benchmark_statistics " + log.string() + " -d " + db.string() + " > /dev/null";
    ASSERT_EQ(std::system(convert.c_str()), 0);
    const auto count = dir / "count.txt";
    const std::string query = "sqlite3 " + db.string() +
                              " \"SELECT plannerConfigs.name, COUNT(*), MIN(runs.solved) FROM runs JOIN plannerConfigs"
                              " ON runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name ORDER BY 1;\" > " +
                              count.string();
    ASSERT_EQ(std::system(query.c_str()), 0);
    std::ostringstream rows;
    rows << std::ifstream(count).rdbuf();
    EXPECT_EQ(rows.str(), "geometric_CTopPRM|2|1\ngeometric_PRM|2|1\n");
    fs::remove_all(dir);
}
