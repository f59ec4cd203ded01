#include "scene/WallDecomposition.h"

#include <gtest/gtest.h>

using namespace ctopprm::scene;

//  A wall across y (thickness y in [0, 1]) spanning x [0, 10], z [0, 6],
//  with two windows:
//
//  z 6 +----------------------+
//      |   +--+        +--+   |
//    3 |   |  |        |  |   |
//      |   +--+        +--+   |
//    0 +----------------------+ x
//      0   2  3        7  8   10
TEST(WallDecomposition, SolidBoxesCoverTheWallButNotItsHoles)
{
    Wall wall;
    wall.axis = 1;
    wall.thicknessMin = 0;
    wall.thicknessMax = 1;
    wall.extentMin = {0, 0};
    wall.extentMax = {10, 6};
    wall.holes = {{{2, 2}, {3, 4}}, {{7, 2}, {8, 4}}};
    const auto boxes = decomposeWall(wall);
    double volume = 0;
    for (const auto &b : boxes)
        volume += b.size().prod();
    EXPECT_NEAR(volume, 10 * 6 - 2 * 2, 1e-12);
    auto solid = [&](double x, double z) {
        for (const auto &b : boxes)
            if (b.contains({x, 0.5, z}))
                return true;
        return false;
    };
    for (double x = 0.05; x < 10; x += 0.1)
        for (double z = 0.05; z < 6; z += 0.1)
        {
            const bool inHole = ((x > 2 && x < 3) || (x > 7 && x < 8)) && z > 2 && z < 4;
            EXPECT_EQ(solid(x, z), !inHole) << x << ", " << z;
        }
    // Columns merged: 3 full columns and 2 split in two.
    EXPECT_EQ(boxes.size(), 7u);
    const auto hole = holeVolume(wall, 1);
    EXPECT_EQ(hole.min, Eigen::Vector3d(7, 0, 2));
    EXPECT_EQ(hole.max, Eigen::Vector3d(8, 1, 4));
}
