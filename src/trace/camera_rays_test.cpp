#include "trace/camera_rays.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

void expect_direction(Vec3 got, Vec3 want) {
    want = glm::normalize(want);
    EXPECT_NEAR(got.x, want.x, 1e-5f);
    EXPECT_NEAR(got.y, want.y, 1e-5f);
    EXPECT_NEAR(got.z, want.z, 1e-5f);
}

TEST(CameraRays, CentreRayLooksAtTheTarget) {
    Camera camera = Camera::look_at(Vec3(1, 2, 3), Vec3(1, 2, -7), Vec3(0, 1, 0), 60.0f);
    CameraRays rays(camera, 200, 100);
    Ray r = rays.generate(Vec2(100, 50));
    EXPECT_EQ(r.origin, Vec3(1, 2, 3));
    expect_direction(r.direction, Vec3(0, 0, -1));
}

TEST(CameraRays, CornersFollowTheFieldOfViewAndAspect) {
    // 90° vertical field of view, 2:1 image: the top-left corner of the image is at
    // (−2·tan45°, +tan45°, −1) in view space.
    Camera camera = Camera::look_at(Vec3(0), Vec3(0, 0, -1), Vec3(0, 1, 0), 90.0f);
    CameraRays rays(camera, 200, 100);
    expect_direction(rays.generate(Vec2(0, 0)).direction, Vec3(-2, 1, -1));
    expect_direction(rays.generate(Vec2(200, 100)).direction, Vec3(2, -1, -1));
    // Pixel (0, 0)'s centre: x = −2 + 4·0.5/200, y = 1 − 2·0.5/100.
    expect_direction(rays.generate(Vec2(0.5f, 0.5f)).direction, Vec3(-2 + 0.01f, 1 - 0.01f, -1));
}

TEST(CameraRays, CornellBoxCameraMatchesItsFocalLength) {
    // 35 mm lens on a 25 mm film: the top edge of the image is 12.5/35 up per unit forward.
    Camera camera =
        Camera::look_at(Vec3(278, 273, -800), Vec3(278, 273, 0), Vec3(0, 1, 0), 39.3077f);
    CameraRays rays(camera, 512, 512);
    Vec3 d = rays.generate(Vec2(256, 0)).direction;
    EXPECT_NEAR(d.y / d.z, 12.5f / 35.0f, 1e-5f);
    // Looking along +z with y up in a right-handed frame, image right is −x.
    EXPECT_LT(rays.generate(Vec2(512, 256)).direction.x, 0.0f);
}

// Pixels are square whatever camera a file brings: a 2:1 image at 90° vertical sees twice as far
// sideways. (A glTF camera's aspectRatio of 1.5 used to stretch a 4:3 image.)
TEST(CameraRays, PixelsAreSquare) {
    Camera camera = Camera::look_at(Vec3(0), Vec3(0, 0, -1), Vec3(0, 1, 0), 90.0f);
    CameraRays rays(camera, 200, 100);
    expect_direction(rays.generate(Vec2(200, 0)).direction, Vec3(2, 1, -1));
}

}  // namespace
}  // namespace glint
