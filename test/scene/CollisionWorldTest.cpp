#include <ctopprm/scene/CollisionWorld.h>

#include <gtest/gtest.h>

using namespace ctopprm::scene;

namespace
{
    //  Side view (x-z), y in [-1, 1] for the box:
    //
    //  z 2 |      +----+         o  sphere r 0.5 at (6, 0, 1)
    //      |      |box |        ( )
    //    0 +------+----+---------------  cylinder r 0.3 at (0, 3), z [0, 2]
    //      0      2    3         6
    CollisionWorld world()
    {
        Mesh tetra;
        tetra.vertices = {{10, 0, 0}, {11, 0, 0}, {10, 1, 0}, {10, 0, 1}};
        tetra.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
        Box rotated{{0, -5, 1}, {2, 0.2, 2}};
        rotated.rotation = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        return CollisionWorld(
            {Box{{2.5, 0, 1}, {1, 2, 2}}, Cylinder{{0, 3}, 0.3, 0, 2}, Sphere{{6, 0, 1}, 0.5}, tetra, rotated});
    }
} // namespace

TEST(CollisionWorld, SphereQueriesKeepTheRadiusFromEveryShape)
{
    const auto w = world();
    EXPECT_EQ(w.obstacleCount(), 5u);
    EXPECT_FALSE(w.sphereFree({2.5, 0, 1}, 0.1));  // inside the box
    EXPECT_FALSE(w.sphereFree({1.8, 0, 1}, 0.25)); // 0.2 from its face
    EXPECT_TRUE(w.sphereFree({1.8, 0, 1}, 0.15));
    EXPECT_FALSE(w.sphereFree({0, 3.5, 1}, 0.25));       // 0.2 from the cylinder
    EXPECT_TRUE(w.sphereFree({0, 3.5, 3}, 0.25));        // above its top
    EXPECT_FALSE(w.sphereFree({6, 0, 1.7}, 0.25));       // 0.2 from the sphere
    EXPECT_FALSE(w.sphereFree({10.2, 0.2, 0.03}, 0.05)); // touching the mesh's bottom face
    EXPECT_TRUE(w.sphereFree({12, 0, 0}, 0.5));
    // The rotated plate's tip reaches x = 1 cos 45 deg = 0.707.
    EXPECT_FALSE(w.sphereFree({0.65, -5 + 0.65, 1}, 0.05));
    EXPECT_TRUE(w.sphereFree({0.65, -5 - 0.65, 1}, 0.05));
}

TEST(CollisionWorld, CapsuleCatchesAThinObstacleBetweenItsEnds)
{
    const CollisionWorld thin({Box{{0, 0, 0}, {0.01, 10, 10}}});
    EXPECT_FALSE(thin.capsuleFree({-1, 0, 0}, {1, 0, 0}, 0.1));
    EXPECT_TRUE(thin.capsuleFree({-1, 0, 0}, {-0.2, 0, 0}, 0.1));
    EXPECT_FALSE(thin.capsuleFree({-1, 0, 0}, {-0.1, 0, 0}, 0.1)); // the end cap touches it
    EXPECT_TRUE(thin.capsuleFree({-1, 0, 0}, {-1, 0, 0}, 0.1));    // a point is a sphere
}

TEST(CollisionWorld, DistanceToTheNearestObstacle)
{
    const auto w = world();
    EXPECT_NEAR(w.distance({1.5, 0, 1}), 0.5, 1e-6);
    EXPECT_NEAR(w.distance({0, 4, 1}), 0.7, 1e-6);
    EXPECT_DOUBLE_EQ(w.distance({2.5, 0, 1}), 0.0);
    EXPECT_EQ(CollisionWorld({}).distance({0, 0, 0}), std::numeric_limits<double>::infinity());
}

TEST(CollisionWorld, AWatertightMeshIsSolidInside)
{
    const auto w = world();
    // (10.2, 0.2, 0.2) is inside the tetrahedron, more than 0.2 from each face.
    EXPECT_TRUE(w.insideSolidMesh({10.2, 0.2, 0.2}));
    EXPECT_FALSE(w.sphereFree({10.2, 0.2, 0.2}, 0.05));
    EXPECT_FALSE(w.capsuleFree({10.2, 0.2, 0.2}, {10.25, 0.2, 0.2}, 0.05));
    EXPECT_DOUBLE_EQ(w.distance({10.2, 0.2, 0.2}), 0.0);
    EXPECT_FALSE(w.insideSolidMesh({11, 1, 1}));
    // One triangle encloses nothing: only its surface counts.
    Mesh sheet;
    sheet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    sheet.triangles = {{0, 1, 2}};
    const CollisionWorld open({sheet});
    EXPECT_FALSE(open.insideSolidMesh({0.2, 0.2, -0.5}));
    EXPECT_TRUE(open.sphereFree({0.2, 0.2, -0.5}, 0.1));
}
