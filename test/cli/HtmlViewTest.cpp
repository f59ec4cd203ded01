// The --html page in a real browser: Debian's headless Chromium loads it
// (software WebGL), and its screenshot must show every path's colour.

#include "RunCommand.h"
#include "TestDirectory.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <png.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>
#include <set>

namespace fs = std::filesystem;
using ctopprm::testing::runCommand;
using ctopprm::testing::slurp;

namespace
{
    struct Picture
    {
        png_uint_32 width{}, height{};
        std::vector<png_byte> rgba;
    };

    Picture readPng(const fs::path &file)
    {
        png_image image{};
        image.version = PNG_IMAGE_VERSION;
        Picture picture;
        if (!png_image_begin_read_from_file(&image, file.c_str()))
            return picture;
        image.format = PNG_FORMAT_RGBA;
        picture.rgba.resize(PNG_IMAGE_SIZE(image));
        if (png_image_finish_read(&image, nullptr, picture.rgba.data(), 0, nullptr))
        {
            picture.width = image.width;
            picture.height = image.height;
        }
        else
            picture.rgba.clear();
        return picture;
    }

    /// Pixels of \p picture within 10 of \p hex ("#rrggbb") in every channel.
    std::size_t pixelsOf(const Picture &picture, const std::string &hex)
    {
        const long value = std::strtol(hex.c_str() + 1, nullptr, 16);
        const int want[3] = {static_cast<int>((value >> 16) & 0xff), static_cast<int>((value >> 8) & 0xff),
                             static_cast<int>(value & 0xff)};
        std::size_t count = 0;
        for (std::size_t i = 0; i + 3 < picture.rgba.size(); i += 4)
            count += std::abs(picture.rgba[i] - want[0]) <= 10 && std::abs(picture.rgba[i + 1] - want[1]) <= 10 &&
                     std::abs(picture.rgba[i + 2] - want[2]) <= 10;
        return count;
    }

    class HtmlView : public ::testing::TestWithParam<const char *>
    {
    protected:
        void SetUp() override
        {
            if (std::string(CTOPPRM_CHROMIUM).empty())
                GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
            dir_ = ctopprm::test::testDirectory("ctopprm-html-" + std::string(GetParam()));
            fs::remove_all(dir_);
            fs::create_directories(dir_);
        }
        void TearDown() override { fs::remove_all(dir_); }

        /// Chromium, headless, with SwiftShader's software WebGL.
        ctopprm::testing::Outcome browser(const std::string &arguments, const std::string &url) const
        {
            return runCommand(std::string(CTOPPRM_CHROMIUM) +
                                  " --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader"
                                  " --user-data-dir=" +
                                  (dir_ / "profile").string() + " --window-size=1000,700 --virtual-time-budget=5000 " +
                                  arguments + " '" + url + "'",
                              dir_ / "chromium.txt");
        }

        fs::path dir_;
    };
} // namespace

TEST_P(HtmlView, PageLoadsWithoutErrorsAndShowsEveryPathInItsColour)
{
    const auto page = dir_ / "view.html";
    const auto scene = std::string(CTOPPRM_SCENES_DIR) + "/" + GetParam() + ".yaml";
    const auto plan =
        runCommand(std::string(CTOPPRM_CLI) + " plan " + scene + " --html " + page.string(), dir_ / "plan.txt");
    ASSERT_EQ(plan.status, 0) << plan.err;

    // The colours the page gives its paths, from the data it embeds.
    const std::string html = slurp(page);
    const std::string dataElement = "<script id=\"ctopprm-data\" type=\"application/json\">";
    const auto begin = html.find(dataElement);
    ASSERT_NE(begin, std::string::npos);
    const auto from = begin + dataElement.size();
    const auto data = nlohmann::json::parse(html.substr(from, html.find("</script>", from) - from));
    std::set<std::string> colours;
    for (const auto &p : data.at("paths"))
        colours.insert(p.at("colour").get<std::string>());
    ASSERT_FALSE(colours.empty());
    // Self-contained: no script, style sheet or image comes from elsewhere.
    for (const char *reference : {"<script src", "<link", "<img", "<iframe"})
        EXPECT_EQ(html.find(reference), std::string::npos) << "the page refers to a file: " << reference;

    // Every layer drawn once: the roadmap, clusters and cluster graph too.
    const auto dom = browser("--dump-dom", "file://" + page.string() + "#all-layers");
    ASSERT_EQ(dom.status, 0) << dom.err;
    EXPECT_NE(dom.out.find("data-status=\"ready\""), std::string::npos) << "the page did not finish drawing";
    const auto errors = dom.out.find("data-errors");
    EXPECT_EQ(errors, std::string::npos) << dom.out.substr(errors, dom.out.find('>', errors) - errors);

    // Without the panel, whose legend shows the colours too.
    const auto shot = dir_ / "view.png";
    const auto screenshot = browser("--screenshot=" + shot.string(), "file://" + page.string() + "#picture-only");
    ASSERT_EQ(screenshot.status, 0) << screenshot.err;
    const Picture picture = readPng(shot);
    ASSERT_GT(picture.width, 0u) << "no screenshot";
    for (const auto &colour : colours)
        EXPECT_GE(pixelsOf(picture, colour), 50u) << "path colour " << colour << " is not in the picture";
}

INSTANTIATE_TEST_SUITE_P(Scenes, HtmlView, ::testing::Values("building", "windows-1-3-1"),
                         [](const auto &info) { return std::regex_replace(info.param, std::regex("-"), "_"); });
