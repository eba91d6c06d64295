#include "accel/intersect.h"

#include <gtest/gtest.h>

#include <vector>

namespace glint {
namespace {

Ray ray(Vec3 o, Vec3 d) { return Ray{o, d, 0.0f, kInfinity}; }

TEST(IntersectTriangle, HitsInsideWithBarycentrics) {
    ShapeHit hit;
    ASSERT_TRUE(intersect_triangle(ray(Vec3(0.25f, 0.25f, 1), Vec3(0, 0, -1)), Vec3(0, 0, 0),
                                   Vec3(1, 0, 0), Vec3(0, 1, 0), hit));
    EXPECT_FLOAT_EQ(hit.t, 1.0f);
    EXPECT_FLOAT_EQ(hit.uv.x, 0.25f);
    EXPECT_FLOAT_EQ(hit.uv.y, 0.25f);
    EXPECT_GT(hit.geometric_normal.z, 0.0f);  // counter-clockwise seen from +z
}

TEST(IntersectTriangle, MissesOutsideAndBehind) {
    ShapeHit hit;
    EXPECT_FALSE(intersect_triangle(ray(Vec3(0.6f, 0.6f, 1), Vec3(0, 0, -1)), Vec3(0),
                                    Vec3(1, 0, 0), Vec3(0, 1, 0), hit));
    EXPECT_FALSE(intersect_triangle(ray(Vec3(0.2f, 0.2f, 1), Vec3(0, 0, 1)), Vec3(0), Vec3(1, 0, 0),
                                    Vec3(0, 1, 0), hit));
}

TEST(IntersectTriangle, SharedEdgeLetsNoRayThrough) {
    // Two triangles of a quad; rays along the diagonal must hit one of them.
    Vec3 a(0, 0, 0), b(1, 0, 0), c(1, 1, 0), d(0, 1, 0);
    for (int i = 1; i < 100; ++i) {
        float s = float(i) / 100.0f;
        Ray r = ray(Vec3(s, s, 1), Vec3(0, 0, -1));
        ShapeHit h;
        EXPECT_TRUE(intersect_triangle(r, a, b, c, h) || intersect_triangle(r, a, c, d, h)) << s;
    }
}

TEST(IntersectSphere, HitsNearSideFromOutsideAndFarSideFromInside) {
    Sphere s{Vec3(0, 0, -5), 1.0f};
    ShapeHit hit;
    ASSERT_TRUE(intersect_sphere(ray(Vec3(0), Vec3(0, 0, -1)), s, hit));
    EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
    ASSERT_TRUE(intersect_sphere(ray(Vec3(0, 0, -5), Vec3(0, 0, -1)), s, hit));
    EXPECT_NEAR(hit.t, 1.0f, 1e-5f);
    EXPECT_FALSE(intersect_sphere(ray(Vec3(0, 2, 0), Vec3(0, 0, -1)), s, hit));
}

TEST(IntersectSphere, UnnormalisedDirectionKeepsTheParameter) {
    Sphere s{Vec3(0, 0, -5), 1.0f};
    ShapeHit hit;
    ASSERT_TRUE(intersect_sphere(ray(Vec3(0), Vec3(0, 0, -2)), s, hit));
    EXPECT_NEAR(hit.t, 2.0f, 1e-5f);
}

TEST(IntersectSphere, FarAwaySmallSphereIsStillAccurate) {
    // The naive quadratic loses every digit here; the stable form keeps t to float precision.
    Sphere s{Vec3(0, 0, -1e4f), 0.01f};
    ShapeHit hit;
    ASSERT_TRUE(intersect_sphere(ray(Vec3(0), Vec3(0, 0, -1)), s, hit));
    EXPECT_NEAR(hit.t, 1e4f - 0.01f, 2e-3f);
}

TEST(IntersectPlane, FollowsTheFormula) {
    Plane p{Vec3(0, -1, 0), Vec3(0, 1, 0)};
    ShapeHit hit;
    Vec3 d = glm::normalize(Vec3(0, -1, -1));
    ASSERT_TRUE(intersect_plane(ray(Vec3(0), d), p, hit));
    EXPECT_NEAR(hit.t, std::sqrt(2.0f), 1e-5f);  // t = ((P1 − e)·n)/(d·n)
    EXPECT_FALSE(intersect_plane(ray(Vec3(0), Vec3(1, 0, 0)), p, hit));  // parallel
}

TEST(IntersectPolygon, ConcavePolygonUsesEvenOddRule) {
    // An L shape in z = 0: the notch at (1.5, 1.5) is outside.
    std::vector<Vec3> v = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0),
                           Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0, 2, 0)};
    Polygon poly{0, uint32_t(v.size()), Vec3(0, 0, 1)};
    ShapeHit hit;
    EXPECT_TRUE(intersect_polygon(ray(Vec3(0.5f, 1.5f, 1), Vec3(0, 0, -1)), poly, v.data(), hit));
    EXPECT_TRUE(intersect_polygon(ray(Vec3(1.5f, 0.5f, 1), Vec3(0, 0, -1)), poly, v.data(), hit));
    EXPECT_FALSE(intersect_polygon(ray(Vec3(1.5f, 1.5f, 1), Vec3(0, 0, -1)), poly, v.data(), hit));
    EXPECT_FALSE(intersect_polygon(ray(Vec3(2.5f, 0.5f, 1), Vec3(0, 0, -1)), poly, v.data(), hit));
}

TEST(IntersectBox, EntryFaceFromOutsideExitFaceFromInside) {
    Box b{Vec3(-1), Vec3(1)};
    ShapeHit hit;
    ASSERT_TRUE(intersect_box(ray(Vec3(0, 0, 5), Vec3(0, 0, -1)), b, hit));
    EXPECT_NEAR(hit.t, 4.0f, 1e-6f);
    EXPECT_EQ(hit.geometric_normal, Vec3(0, 0, 1));
    ASSERT_TRUE(intersect_box(ray(Vec3(0), Vec3(1, 0, 0)), b, hit));
    EXPECT_NEAR(hit.t, 1.0f, 1e-6f);
    EXPECT_EQ(hit.geometric_normal, Vec3(1, 0, 0));
    EXPECT_FALSE(intersect_box(ray(Vec3(0, 3, 5), Vec3(0, 0, -1)), b, hit));
}

TEST(IntersectBox, AxisParallelRayInAFacePlaneDoesNotProduceNaN) {
    Box b{Vec3(-1), Vec3(1)};
    ShapeHit hit;
    bool found = intersect_box(ray(Vec3(-5, 1, 0), Vec3(1, 0, 0)), b, hit);
    if (found) {
        EXPECT_TRUE(std::isfinite(hit.t));
    }
}

}  // namespace
}  // namespace glint
