#include <ctopprm/CTopPRMSettings.h>

#include <gtest/gtest.h>

using namespace ctopprm;

TEST(PlannerSettings, DefaultsAreThePapersWindowsSettingsAndValid)
{
    const CTopPRMSettings s;
    EXPECT_EQ(s.samples, 500u);
    EXPECT_EQ(s.maxClusters, 9u);
    EXPECT_DOUBLE_EQ(s.kappaP, 1.8);
    EXPECT_DOUBLE_EQ(s.kappaS, 1.5);
    EXPECT_DOUBLE_EQ(s.ellipseRatio, 3.0);
    EXPECT_NO_THROW(s.validate());
}

TEST(PlannerSettings, SetsAndGetsByParameterName)
{
    CTopPRMSettings s;
    setSetting(s, "kappa_s", "1.75");
    setSetting(s, "samples", "1e3");
    EXPECT_DOUBLE_EQ(s.kappaS, 1.75);
    EXPECT_EQ(s.samples, 1000u);
    EXPECT_EQ(getSetting(s, "samples"), "1000");
    EXPECT_EQ(settingNames<CTopPRMSettings>().size(), 17u);
}

TEST(PlannerSettings, RejectsBadValuesWithTheirName)
{
    CTopPRMSettings s;
    auto message = [&](const std::string &name, const std::string &value) {
        try
        {
            setSetting(s, name, value);
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("kappa_s", "0.5").find("kappa_s"), std::string::npos);
    EXPECT_NE(message("samples", "-3").find("-3 is outside [3, 1e+07]"), std::string::npos);
    EXPECT_NE(message("samples", "2.5").find("samples"), std::string::npos);
    EXPECT_NE(message("kappa_p", "nan").find("kappa_p"), std::string::npos);
    EXPECT_NE(message("kappa_p", "fast").find("not a number"), std::string::npos);
    EXPECT_NE(message("frobnicate", "1").find("unknown setting 'frobnicate'"), std::string::npos);
    EXPECT_DOUBLE_EQ(s.kappaS, 1.5);
    s.minClusters = 10;
    EXPECT_THROW(s.validate(), std::invalid_argument);
}
