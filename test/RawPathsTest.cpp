#include <ctopprm/RawPaths.h>

#include "TestWorlds.h"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>

using namespace ctopprm;

TEST(RawPaths, ViewsKeepTheirStatesAliveAndCopiesOwnTheirs)
{
    const auto si = test::planarWorld(10, 10, {});
    std::optional<RawPaths> raw;
    {
        auto edge = std::make_shared<ompl::geometric::PathGeometric>(test::polyline(si, {{1, 1}, {2, 3}, {5, 1}}));
        raw.emplace(std::vector<std::shared_ptr<const ompl::geometric::PathGeometric>>{edge}, 2);
        raw->addView(si, {edge->getState(2), edge->getState(1)});
        raw->addView(si, {edge->getState(0), edge->getState(1), edge->getState(2)});
        ASSERT_EQ(raw->paths()[0].getState(1), edge->getState(1));
    }
    // The edge's last other owner is gone; the views hold it.
    ASSERT_EQ(raw->size(), 2u);
    EXPECT_EQ(test::xy(raw->paths()[0].getState(0)), std::make_pair(5.0, 1.0));
    ompl::geometric::PathGeometric copy = raw->paths()[1];
    EXPECT_NE(copy.getState(1), raw->paths()[1].getState(1));
    EXPECT_EQ(test::xy(copy.getState(1)), std::make_pair(2.0, 3.0));
    // Moved, the views stay valid; the moved-from object holds none.
    RawPaths moved = std::move(*raw);
    EXPECT_TRUE(raw->empty());
    raw.reset();
    EXPECT_EQ(test::xy(moved.paths()[1].getState(2)), std::make_pair(5.0, 1.0));
    EXPECT_EQ(test::xy(copy.getState(2)), std::make_pair(5.0, 1.0));
}

TEST(RawPaths, RefusesViewsBeyondTheRoomMadeOrAmongPathsOfTheirOwn)
{
    const auto si = test::planarWorld(10, 10, {});
    auto edge = std::make_shared<ompl::geometric::PathGeometric>(test::polyline(si, {{1, 1}, {5, 1}}));
    RawPaths views({edge}, 1);
    views.addView(si, {edge->getState(0), edge->getState(1)});
    EXPECT_THROW(views.addView(si, {edge->getState(0)}), std::invalid_argument);
    std::vector<ompl::geometric::PathGeometric> owned;
    owned.push_back(test::polyline(si, {{1, 1}, {5, 5}}));
    RawPaths own(std::move(owned));
    EXPECT_THROW(own.addView(si, {edge->getState(0)}), std::invalid_argument);
    ASSERT_EQ(own.size(), 1u);
    EXPECT_EQ(test::xy(own.paths()[0].getState(1)), std::make_pair(5.0, 5.0));
}
