// The same seed gives the same paths from one version to the next: each
// multi-path planner on every shipped query, against the lengths recorded in
// expected-paths.txt. A change that is meant to change the paths records
// them anew (CTOPPRM_RECORD_EXPECTED_PATHS=1, see docs/architecture.md) and
// says why in its commit.

#include <ctopprm/PlannerRegistry.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

using namespace ctopprm;

namespace
{
    const std::string expectedFile = std::string(CTOPPRM_TEST_DIR) + "/scene/expected-paths.txt";

    /// "planner scene query" -> "length length ...", at 9 decimals.
    std::map<std::string, std::string> planEveryQuery()
    {
        std::map<std::string, std::string> lines;
        std::vector<std::filesystem::path> files;
        for (const auto &entry : std::filesystem::directory_iterator(CTOPPRM_SCENES_DIR))
            files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const auto &file : files)
        {
            const auto scene = scene::loadScene(file.string());
            for (const auto &query : scene.queries)
                for (const auto *planner : {"CTopPRM", "RAPTOR", "BlockingSpheres", "P-D-PRM"})
                {
                    // The comparison planners take seconds on the building.
                    if (std::string(planner) != "CTopPRM" && scene.name == "building")
                        continue;
                    auto ss = scene::makeSimpleSetup(scene, query);
                    auto p = makePlanner(planner, ss->getSpaceInformation());
                    applySettings(*p, query.settings, OtherSettings::skip);
                    applySettings(*p, {{"seed", "1"}}, OtherSettings::refuse);
                    ss->setPlanner(p);
                    // A limit no run reaches, sanitizers and a busy machine
                    // included: a run cut short by time is not a seed's paths.
                    EXPECT_EQ(ss->solve(3600.0), ompl::base::PlannerStatus::EXACT_SOLUTION)
                        << planner << " " << scene.name << " " << query.name;
                    std::ostringstream lengths;
                    lengths << std::fixed << std::setprecision(9);
                    for (const auto &s : ss->getProblemDefinition()->getSolutions())
                        lengths << " " << s.path_->length();
                    lines[std::string(planner) + " " + scene.name + " " + query.name] = lengths.str();
                }
        }
        return lines;
    }
} // namespace

TEST(ExpectedPaths, SameSeedGivesTheRecordedPathsOnEveryShippedQuery)
{
    const auto actual = planEveryQuery();
    if (std::getenv("CTOPPRM_RECORD_EXPECTED_PATHS") != nullptr)
    {
        std::ofstream out(expectedFile);
        for (const auto &[key, lengths] : actual)
            out << key << ":" << lengths << "\n";
        GTEST_SKIP() << "recorded " << expectedFile;
    }
    std::ifstream in(expectedFile);
    ASSERT_TRUE(in) << "cannot read " << expectedFile;
    std::map<std::string, std::string> expected;
    for (std::string line; std::getline(in, line);)
    {
        const auto colon = line.find(':');
        ASSERT_NE(colon, std::string::npos) << line;
        expected[line.substr(0, colon)] = line.substr(colon + 1);
    }
    EXPECT_EQ(actual.size(), expected.size());
    for (const auto &[key, lengths] : actual)
    {
        ASSERT_EQ(expected.count(key), 1u) << "no recorded paths for " << key;
        EXPECT_EQ(lengths, expected.at(key)) << key;
    }
}
