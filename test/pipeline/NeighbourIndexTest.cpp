#include "pipeline/NeighbourIndex.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

using namespace ctopprm;
namespace ob = ompl::base;

namespace
{
    /// A roadmap of \p count states, every coordinate uniform in [0, 10]
    /// (an angle in [-pi, pi]) with a fixed seed, each vertex indexed; with
    /// \p clumped all but one in twenty within [5, 5.01].
    struct RandomRoadmap
    {
        RandomRoadmap(const ob::StateSpacePtr &space, std::size_t count, bool clumped = false)
            : clumped(clumped)
            , si(makeSpaceInformation(space))
            , start(si)
            , goal(si)
            , roadmap(si, draw(start), draw(goal))
            , index(roadmap)
        {
            while (roadmap.vertexCount() < count)
                roadmap.addVertex(draw(start));
            for (Vertex v = 0; v < roadmap.vertexCount(); ++v)
                index.add(v);
        }

        static ob::SpaceInformationPtr makeSpaceInformation(const ob::StateSpacePtr &space)
        {
            space->setup();
            return std::make_shared<ob::SpaceInformation>(space);
        }

        /// Draws into \p state and returns it.
        const ob::State *draw(ob::ScopedState<> &state)
        {
            std::vector<double> reals(si->getStateDimension());
            const bool inClump = clumped && rng.uniformInt(0, 19) != 0;
            for (double &x : reals)
                x = inClump ? rng.uniformReal(5.0, 5.01) : rng.uniformReal(0.0, 10.0);
            if (si->getStateSpace()->getType() == ob::STATE_SPACE_SE2)
                reals[2] = rng.uniformReal(-3.14159, 3.14159);
            si->getStateSpace()->copyFromReals(state.get(), reals);
            return state.get();
        }

        /// The k nearest of v by brute force, nearest first, ties by index.
        std::vector<Vertex> bruteForce(Vertex v, std::size_t k) const
        {
            std::vector<std::pair<double, Vertex>> all;
            for (Vertex u = 0; u < roadmap.vertexCount(); ++u)
                all.emplace_back(si->distance(roadmap.state(v), roadmap.state(u)), u);
            std::sort(all.begin(), all.end());
            std::vector<Vertex> nearest;
            for (std::size_t i = 0; i < std::min(k, all.size()); ++i)
                nearest.push_back(all[i].second);
            return nearest;
        }

        void expectExactNearest(std::size_t k, std::size_t stride)
        {
            std::vector<Vertex> found;
            for (Vertex v = 0; v < roadmap.vertexCount(); v += stride)
            {
                index.nearestK(v, k, found);
                ASSERT_EQ(found, bruteForce(v, k)) << "vertex " << v;
            }
        }

        bool clumped;
        ob::SpaceInformationPtr si;
        ompl::RNG rng{5};
        ob::ScopedState<> start;
        ob::ScopedState<> goal;
        Roadmap roadmap;
        NeighbourIndex index;
    };

    ob::StateSpacePtr box(unsigned int dimension)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
        space->setBounds(0.0, 10.0);
        return space;
    }

    ob::StateSpacePtr box3()
    {
        return box(3);
    }
} // namespace

TEST(NeighbourIndex, FindsTheExactKNearestInRn)
{
    // Space's grids, then the k-d trees of higher dimensions.
    for (const unsigned int dimension : {3u, 5u})
    {
        RandomRoadmap small(box(dimension), 300);
        small.expectExactNearest(14, 1);
        // More than one index (4096 points each): the answers are merged.
        RandomRoadmap large(box(dimension), 9000);
        large.expectExactNearest(14, 97);
    }
}

TEST(NeighbourIndex, FindsTheExactKNearestInThePlane)
{
    // The plane's uniform grids, one and then three (4096 points each).
    RandomRoadmap small(box(2), 300);
    small.expectExactNearest(14, 1);
    small.expectExactNearest(1, 1);
    small.expectExactNearest(300, 37);
    RandomRoadmap large(box(2), 9000);
    large.expectExactNearest(14, 97);
}

TEST(NeighbourIndex, FindsTheExactKNearestOfAClumpWithFewFarAway)
{
    // A grid of such points would be crowded: its chunk takes a k-d tree.
    for (const unsigned int dimension : {2u, 3u})
    {
        RandomRoadmap clump(box(dimension), 2000, true);
        clump.expectExactNearest(14, 3);
    }
}

TEST(NeighbourIndex, FindsTheExactKNearestWhileVerticesAreAdded)
{
    // Asked between additions, as a roadmap grown batch by batch asks: at a
    // full tree's last point and past it, and after the coordinates moved.
    RandomRoadmap r(box3(), 4300);
    NeighbourIndex growing(r.roadmap);
    std::vector<Vertex> found;
    Vertex added = 0;
    for (const Vertex upTo :
         {Vertex{1}, Vertex{2}, Vertex{100}, Vertex{4095}, Vertex{4096}, Vertex{4097}, Vertex{4300}})
    {
        for (; added < upTo; ++added)
            growing.add(added);
        for (Vertex v = 0; v < added; v += 1 + added / 7)
        {
            std::vector<std::pair<double, Vertex>> all;
            for (Vertex u = 0; u < added; ++u)
                all.emplace_back(r.si->distance(r.roadmap.state(v), r.roadmap.state(u)), u);
            std::sort(all.begin(), all.end());
            std::vector<Vertex> expected;
            for (std::size_t i = 0; i < std::min<std::size_t>(14, all.size()); ++i)
                expected.push_back(all[i].second);
            growing.nearestK(v, 14, found);
            ASSERT_EQ(found, expected) << "vertex " << v << " of " << added;
        }
    }
}

TEST(NeighbourIndex, FindsTheExactKNearestInAnyOtherSpace)
{
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(10.0);
    space->setBounds(bounds);
    RandomRoadmap roadmap(space, 500);
    roadmap.expectExactNearest(14, 1);
}

TEST(NeighbourIndex, ReturnsEveryVertexWhenKExceedsThem)
{
    RandomRoadmap roadmap(box3(), 5);
    std::vector<Vertex> found;
    roadmap.index.nearestK(3, 10, found);
    EXPECT_EQ(found, roadmap.bruteForce(3, 10));
    EXPECT_EQ(found.size(), 5u);
}

TEST(NeighbourIndex, RefusesAVertexAddedOutOfOrder)
{
    RandomRoadmap roadmap(box3(), 5);
    NeighbourIndex other(roadmap.roadmap);
    other.add(0);
    EXPECT_THROW(other.add(2), std::invalid_argument);
}
