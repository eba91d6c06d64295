#include "accel/accelerator.h"

#include <gtest/gtest.h>

#include "support/test_support.h"

// Behaviour every accelerator must share, checked on each.

namespace glint {
namespace {

class EveryAccelerator : public ::testing::TestWithParam<AcceleratorKind> {};

TEST_P(EveryAccelerator, OneSidedMaterialHidesBackFacesOnly) {
    test::SceneJob scene = test::scene_from_json(R"({
        "materials": {"one": {"one_sided": true}},
        "objects": [{"type": "polygon", "material": "one",
                     "vertices": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]}]})");
    auto accel = make_accelerator(scene, GetParam());
    const Accelerator& bf = *accel;
    Hit hit;
    EXPECT_TRUE(bf.intersect(Ray{Vec3(0, 0, 2), Vec3(0, 0, -1)}, hit));   // front (normal +z)
    EXPECT_FALSE(bf.intersect(Ray{Vec3(0, 0, -2), Vec3(0, 0, 1)}, hit));  // back
}

TEST_P(EveryAccelerator, InstanceTransformMovesAndScalesShapes) {
    test::SceneJob scene = test::scene_from_json(R"({"objects": [{"type": "sphere", "radius": 1,
        "transform": {"translate": [0, 0, -10], "scale": [2, 1, 1]}}]})");
    auto accel = make_accelerator(scene, GetParam());
    const Accelerator& bf = *accel;
    Hit hit;
    ASSERT_TRUE(bf.intersect(Ray{Vec3(5, 0, -10), Vec3(-1, 0, 0)}, hit));
    EXPECT_NEAR(hit.t, 3.0f, 1e-4f);  // the ellipsoid reaches x = 2
    EXPECT_NEAR(hit.geometric_normal.x, 1.0f, 1e-5f);
    // Normals move by the inverse transpose: at 45° on the unit sphere, the ellipsoid's normal
    // is (1/2, 1, 0) normalised, not (1, 1, 0).
    float c = std::sqrt(0.5f);
    Vec3 n = glm::normalize(Vec3(0.5f, 1.0f, 0.0f));
    Vec3 surface(2 * c, c, -10);
    ASSERT_TRUE(bf.intersect(Ray{surface + 5.0f * n, -n}, hit));
    EXPECT_NEAR(hit.t, 5.0f, 1e-4f);
    EXPECT_NEAR(hit.shading_normal.x, n.x, 1e-4f);
    EXPECT_NEAR(hit.shading_normal.y, n.y, 1e-4f);
}

TEST_P(EveryAccelerator, OccludedAgreesWithIntersectAndHonoursTMax) {
    test::SceneJob scene = test::scene_from_json(R"({"objects": [
        {"type": "sphere", "center": [0, 0, -5], "radius": 1},
        {"type": "plane", "point": [0, -2, 0], "normal": [0, 1, 0]},
        {"type": "box", "min": [3, -1, -6], "max": [5, 1, -4]}]})");
    auto accel = make_accelerator(scene, GetParam());
    EXPECT_TRUE(accel->occluded(Ray{Vec3(0), Vec3(0, 0, -1), 0.0f, kInfinity}));
    EXPECT_FALSE(
        accel->occluded(Ray{Vec3(0), Vec3(0, 0, -1), 0.0f, 3.9f}));  // stops short of the sphere
    EXPECT_TRUE(accel->occluded(Ray{Vec3(0), Vec3(0, -1, 0), 0.0f, kInfinity}));  // the plane
    EXPECT_FALSE(accel->occluded(Ray{Vec3(0), Vec3(0, 1, 0), 0.0f, kInfinity}));
    Hit hit;
    ASSERT_TRUE(accel->intersect(Ray{Vec3(4, 0, 0), Vec3(0, 0, -1), 0.0f, kInfinity}, hit));
    EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
    EXPECT_EQ(hit.instance, 2u);
}

INSTANTIATE_TEST_SUITE_P(All, EveryAccelerator,
                         ::testing::Values(AcceleratorKind::kBruteForce, AcceleratorKind::kBvh,
                                           AcceleratorKind::kEmbree),
                         [](const ::testing::TestParamInfo<AcceleratorKind>& param_info) {
                             switch (param_info.param) {
                                 case AcceleratorKind::kBruteForce:
                                     return "BruteForce";
                                 case AcceleratorKind::kBvh:
                                     return "Bvh";
                                 case AcceleratorKind::kEmbree:
                                     return "Embree";
                             }
                             return "Unknown";
                         });

}  // namespace
}  // namespace glint
