#include <ctopprm/scene/GateLabeller.h>

#include <gtest/gtest.h>

using namespace ctopprm::scene;

namespace
{
    //  y
    //  4 |  [A]      [B]       two windows in a wall at y = 2
    //  2 |==[ ]======[ ]====
    //  0 |  S         G
    //      1  2     5  6
    const std::vector<Gate> gates{{"A", {{1, 1.8, 0}, {2, 2.2, 5}}}, {"B", {{5, 1.8, 0}, {6, 2.2, 5}}}};
} // namespace

TEST(GateLabeller, ListsGatesInTheOrderAPathEntersThem)
{
    EXPECT_EQ(gateLabel({{1.5, 0, 1}, {1.5, 4, 1}}, gates), (std::vector<std::string>{"A"}));
    EXPECT_EQ(gateLabel({{1.5, 0, 1}, {1.5, 4, 1}, {5.5, 4, 1}, {5.5, 0, 1}}, gates),
              (std::vector<std::string>{"A", "B"}));
    EXPECT_EQ(gateLabel({{5.5, 0, 1}, {5.5, 4, 1}, {1.5, 4, 1}, {1.5, 0, 1}}, gates),
              (std::vector<std::string>{"B", "A"}));
    // One segment through both, from the right.
    EXPECT_EQ(gateLabel({{7, 2, 1}, {0, 2, 1}}, gates), (std::vector<std::string>{"B", "A"}));
}

TEST(GateLabeller, MergesRepeatsAndIgnoresMisses)
{
    // Two segments inside A count once.
    EXPECT_EQ(gateLabel({{1.5, 0, 1}, {1.5, 2, 1}, {1.5, 4, 1}}, gates), (std::vector<std::string>{"A"}));
    EXPECT_TRUE(gateLabel({{0, 0, 1}, {7, 0, 1}}, gates).empty());
    EXPECT_EQ(labelText({}), "-");
    EXPECT_EQ(labelText({"A", "B"}), "A B");
}
