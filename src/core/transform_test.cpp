#include "core/transform.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

void expect_near(Vec3 a, Vec3 b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

TEST(Transform, ComposesTranslateRotateScaleInOrder) {
    Transform t = Transform::translate(Vec3(1, 2, 3)) * Transform::rotate(90.0f, Vec3(0, 0, 1)) *
                  Transform::scale(Vec3(2.0f));
    // (1,0,0) scaled to (2,0,0), rotated about z to (0,2,0), moved to (1,4,3).
    expect_near(t.point(Vec3(1, 0, 0)), Vec3(1, 4, 3));
    expect_near(t.vector(Vec3(1, 0, 0)), Vec3(0, 2, 0));
}

TEST(Transform, InverseUndoesTheTransform) {
    Transform t = Transform::translate(Vec3(-3, 1, 7)) * Transform::rotate(33.0f, Vec3(1, 2, 3)) *
                  Transform::scale(Vec3(0.5f, 2.0f, 3.0f));
    Vec3 p(0.3f, -1.2f, 4.0f);
    expect_near(t.inverse_point(t.point(p)), p, 1e-4f);
    Mat4 identity = t.matrix * t.inverse;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(identity[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
}

TEST(Transform, NormalsStayPerpendicularUnderNonUniformScale) {
    Transform t = Transform::scale(Vec3(4.0f, 1.0f, 1.0f));
    // A plane tilted 45° about z: tangent (1,1,0), normal (1,−1,0).
    Vec3 tangent = t.vector(Vec3(1, 1, 0));
    Vec3 normal = t.normal(Vec3(1, -1, 0));
    EXPECT_NEAR(glm::dot(tangent, normal), 0.0f, 1e-6f);
}

TEST(Transform, BoundsOfARotatedBoxEncloseEveryCorner) {
    Bounds3 b;
    b.grow(Vec3(-1.0f));
    b.grow(Vec3(1.0f));
    Bounds3 r = Transform::rotate(45.0f, Vec3(0, 1, 0)).apply(b);
    EXPECT_NEAR(r.max.x, std::sqrt(2.0f), 1e-5f);
    EXPECT_NEAR(r.min.z, -std::sqrt(2.0f), 1e-5f);
    EXPECT_NEAR(r.max.y, 1.0f, 1e-6f);
}

TEST(Transform, MirrorFlipsHandedness) {
    EXPECT_TRUE(Transform::scale(Vec3(-1, 1, 1)).flips_handedness());
    EXPECT_FALSE(Transform::rotate(120.0f, Vec3(1, 1, 0)).flips_handedness());
}

}  // namespace
}  // namespace glint
