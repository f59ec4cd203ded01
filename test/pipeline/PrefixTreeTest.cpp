#include "pipeline/PrefixTree.h"

#include "TestWorlds.h"

#include <gtest/gtest.h>

using namespace ctopprm;

TEST(PrefixTree, MatchesTheEarlierPathWithTheLongestCommonPrefix)
{
    const auto si = test::planarWorld(5, 5, {});
    const auto a = test::polyline(si, {{0, 0}, {1, 1}, {2, 1}, {3, 3}});
    const auto b = test::polyline(si, {{0, 0}, {1, 1}, {2, 2}, {3, 3}});
    const auto c = test::polyline(si, {{0, 0}, {1, 1}, {2, 2}, {2, 3}, {3, 3}});
    const auto d = test::polyline(si, {{0, 0}, {1, 1}, {2, 1}, {3, 3}});
    PrefixTree tree;
    EXPECT_FALSE(tree.add(a, 0));
    const auto matchB = tree.add(b, 1);
    ASSERT_TRUE(matchB);
    EXPECT_EQ(matchB->path, 0u);
    EXPECT_EQ(matchB->states, 2u);
    const auto matchC = tree.add(c, 2);
    ASSERT_TRUE(matchC);
    EXPECT_EQ(matchC->path, 1u);
    EXPECT_EQ(matchC->states, 3u);
    // A copy of the first path shares all of it.
    const auto matchD = tree.add(d, 3);
    ASSERT_TRUE(matchD);
    EXPECT_EQ(matchD->path, 0u);
    EXPECT_EQ(matchD->states, 4u);
}

TEST(PrefixTree, MatchesNothingForAnotherStart)
{
    const auto si = test::planarWorld(5, 5, {});
    const auto a = test::polyline(si, {{0, 0}, {1, 1}});
    const auto b = test::polyline(si, {{0, 1}, {1, 1}});
    const auto c = test::polyline(si, {{0, 1}, {2, 2}});
    PrefixTree tree;
    EXPECT_FALSE(tree.add(a, 0));
    EXPECT_FALSE(tree.add(b, 1));
    const auto match = tree.add(c, 2);
    ASSERT_TRUE(match);
    EXPECT_EQ(match->path, 1u);
    EXPECT_EQ(match->states, 1u);
}

TEST(PrefixTree, GivesPathsThatEndAlikeTheSameSuffixNodes)
{
    const auto si = test::planarWorld(5, 5, {});
    const auto a = test::polyline(si, {{0, 0}, {1, 1}, {2, 1}, {3, 3}});
    const auto b = test::polyline(si, {{0, 1}, {2, 2}, {2, 1}, {3, 3}});
    const auto c = test::polyline(si, {{1, 0}, {3, 3}});
    PrefixTree tree;
    const auto nodesA = tree.addSuffixes(a, 0);
    ASSERT_EQ(nodesA.size(), 4u);
    const auto nodesB = tree.addSuffixes(b, 1);
    ASSERT_EQ(nodesB.size(), 4u);
    // The last two states are common: one node each, the same on both.
    EXPECT_EQ(nodesB[3], nodesA[3]);
    EXPECT_EQ(nodesB[2], nodesA[2]);
    EXPECT_NE(nodesB[1], nodesA[1]);
    EXPECT_NE(nodesB[0], nodesA[0]);
    const auto nodesC = tree.addSuffixes(c, 2);
    ASSERT_EQ(nodesC.size(), 2u);
    EXPECT_EQ(nodesC[1], nodesA[3]);
    EXPECT_NE(nodesC[0], nodesA[2]);
}
