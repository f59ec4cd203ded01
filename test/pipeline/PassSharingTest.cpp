#include "pipeline/PassSharing.h"

#include <gtest/gtest.h>

#include <vector>

using namespace ctopprm;

TEST(FiledByNode, FindsEachNodesValuesInTheOrderFiled)
{
    FiledByNode<int> filed;
    filed.file(3, 30);
    filed.file(0, 1);
    filed.file(3, 31);
    filed.file(3, 32);
    std::vector<int> seen;
    EXPECT_EQ(filed.find(3,
                         [&](int v) {
                             seen.push_back(v);
                             return false;
                         }),
              nullptr);
    EXPECT_EQ(seen, (std::vector<int>{30, 31, 32}));
    const int *odd = filed.find(3, [](int v) { return v % 2 == 1; });
    ASSERT_NE(odd, nullptr);
    EXPECT_EQ(*odd, 31);
    ASSERT_NE(filed.find(0, [](int) { return true; }), nullptr);
    EXPECT_EQ(*filed.find(0, [](int) { return true; }), 1);
}

TEST(FiledByNode, FindsNothingUnderANodeWithoutValues)
{
    FiledByNode<int> filed;
    EXPECT_EQ(filed.find(0, [](int) { return true; }), nullptr);
    filed.file(2, 5);
    EXPECT_EQ(filed.find(1, [](int) { return true; }), nullptr);
    EXPECT_EQ(filed.find(7, [](int) { return true; }), nullptr);
}
