#include "pipeline/PointGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

using PointGrid = ctopprm::PointGrid<2>;

namespace
{
    using Found = std::vector<std::pair<double, std::size_t>>;

    /// The k nearest of \p query among points begin .. begin + count - 1 by
    /// brute force, nearest first, ties by index.
    Found bruteForce(const std::vector<double> &xy, std::size_t begin, std::size_t count, const double *query,
                     std::size_t k)
    {
        Found all;
        for (std::size_t i = begin; i < begin + count; ++i)
        {
            const double dx = query[0] - xy[2 * i];
            const double dy = query[1] - xy[2 * i + 1];
            all.emplace_back(dx * dx + dy * dy, i);
        }
        std::sort(all.begin(), all.end());
        all.resize(std::min(k, all.size()));
        return all;
    }

    Found search(const PointGrid &grid, const double *query, std::size_t k)
    {
        Found found{{-1.0, 999999}}; // the grid appends after what is there
        grid.search(query, k, found);
        found.erase(found.begin());
        return found;
    }
} // namespace

TEST(PointGrid, FindsTheExactKNearestOfPointsInsideAndOutside)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> coordinate(-2.0, 8.0);
    std::vector<double> xy;
    for (int i = 0; i < 2 * 700; ++i)
        xy.push_back(coordinate(rng));
    // A range of the points, as a forest's full grid holds one.
    const PointGrid grid(xy, 100, 500);
    std::uniform_real_distribution<double> anywhere(-6.0, 12.0);
    for (int trial = 0; trial < 400; ++trial)
    {
        const double query[2] = {anywhere(rng), anywhere(rng)};
        for (const std::size_t k : {1, 2, 14, 60, 600})
            ASSERT_EQ(search(grid, query, k), bruteForce(xy, 100, 500, query, k)) << "trial " << trial << " k " << k;
    }
}

TEST(PointGrid, DegenerateSetsAnswerAsBruteForce)
{
    // Every point on one horizontal line, on one diagonal, all at one place
    // (ties by index), a single point and none.
    std::vector<std::vector<double>> sets(4);
    for (int i = 0; i < 50; ++i)
    {
        sets[0].insert(sets[0].end(), {0.1 * i, 2.0});
        sets[1].insert(sets[1].end(), {0.1 * i, -0.3 * i});
        sets[2].insert(sets[2].end(), {1.5, -1.5});
    }
    sets[3] = {4.0, 4.0};
    const double queries[][2] = {{0.0, 0.0}, {2.5, 2.0}, {1.5, -1.5}, {-30.0, 40.0}, {4.0, 4.0}};
    for (const auto &xy : sets)
    {
        const PointGrid grid(xy, 0, xy.size() / 2);
        for (const auto &query : queries)
            for (const std::size_t k : {1, 3, 14, 100})
                EXPECT_EQ(search(grid, query, k), bruteForce(xy, 0, xy.size() / 2, query, k));
    }
    const PointGrid empty(sets[0], 0, 0);
    EXPECT_TRUE(search(empty, queries[0], 5).empty());
    EXPECT_TRUE(search(PointGrid(sets[0], 0, 50), queries[0], 0).empty());
}

TEST(PointGrid, ClusteredPointsFarFromTheRestAnswerAsBruteForce)
{
    // Most points in a small clump, a few scattered far out: cells sized for
    // the whole span hold the clump in one of them.
    std::mt19937 rng(11);
    std::normal_distribution<double> clump(0.0, 0.01);
    std::uniform_real_distribution<double> far(-100.0, 100.0);
    std::vector<double> xy;
    for (int i = 0; i < 400; ++i)
        xy.insert(xy.end(), {clump(rng), clump(rng)});
    for (int i = 0; i < 20; ++i)
        xy.insert(xy.end(), {far(rng), far(rng)});
    const PointGrid grid(xy, 0, 420);
    for (std::size_t i = 0; i < 420; i += 7)
        ASSERT_EQ(search(grid, &xy[2 * i], 14), bruteForce(xy, 0, 420, &xy[2 * i], 14)) << "point " << i;
}

TEST(PointGrid, FindsTheExactKNearestInSpaceAndOnItsFlatSets)
{
    // Random points in a box, then the same on a plane (no height) and on a
    // line: the grid spreads its cells over the axes the points span.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coordinate(-1.0, 4.0);
    std::uniform_real_distribution<double> anywhere(-3.0, 6.0);
    for (const int flat : {0, 1, 2})
    {
        std::vector<double> xyz;
        for (int i = 0; i < 600; ++i)
        {
            const double x = coordinate(rng);
            xyz.insert(xyz.end(), {x, flat == 2 ? 0.5 * x : coordinate(rng), flat >= 1 ? 1.0 : coordinate(rng)});
        }
        const ctopprm::PointGrid<3> grid(xyz, 0, 600);
        for (int trial = 0; trial < 200; ++trial)
        {
            const double query[3] = {anywhere(rng), anywhere(rng), anywhere(rng)};
            for (const std::size_t k : {1, 14, 700})
            {
                Found all;
                for (std::size_t i = 0; i < 600; ++i)
                {
                    double d2 = 0.0;
                    for (std::size_t a = 0; a < 3; ++a)
                        d2 += (query[a] - xyz[3 * i + a]) * (query[a] - xyz[3 * i + a]);
                    all.emplace_back(d2, i);
                }
                std::sort(all.begin(), all.end());
                all.resize(std::min<std::size_t>(k, all.size()));
                Found found;
                grid.search(query, k, found);
                ASSERT_EQ(found, all) << "flat " << flat << " trial " << trial << " k " << k;
            }
        }
    }
}

TEST(PointGrid, SpansTooSmallOrTooLargeForTheirCellsAnswerAsBruteForce)
{
    // An area that underflows (subnormal sides) and one that overflows: one
    // cell each, searched whole.
    for (const double side : {1e-170, 1e160})
    {
        std::vector<double> xy;
        for (int i = 0; i < 30; ++i)
            xy.insert(xy.end(), {side * ((i * 7) % 30), side * ((i * 11) % 30)});
        const PointGrid grid(xy, 0, 30);
        const double query[2] = {side * 3.3, side * 4.4};
        EXPECT_EQ(search(grid, query, 5), bruteForce(xy, 0, 30, query, 5)) << "side " << side;
    }
}

TEST(PointGrid, CrowdingTellsEvenlySpreadPointsFromAClump)
{
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0);
    std::uniform_real_distribution<double> inClump(5.0, 5.01);
    std::vector<double> even;
    std::vector<double> clumped;
    for (int i = 0; i < 1000; ++i)
    {
        even.insert(even.end(), {coordinate(rng), coordinate(rng)});
        if (i % 20 == 0)
            clumped.insert(clumped.end(), {coordinate(rng), coordinate(rng)});
        else
            clumped.insert(clumped.end(), {inClump(rng), inClump(rng)});
    }
    EXPECT_LT(PointGrid(even, 0, 1000).crowding(), 3.5);
    EXPECT_GT(PointGrid(clumped, 0, 1000).crowding(), 500.0);
    EXPECT_EQ(PointGrid(even, 0, 0).crowding(), 0.0);
}
