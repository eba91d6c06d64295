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

// A thin lens: every ray of a pixel, from any point of the aperture, meets the pinhole ray of
// that pixel on the plane in focus; the origins spread over the aperture's disk.
TEST(CameraRays, ThinLensRaysMeetOnThePlaneInFocus) {
    Camera camera = Camera::look_at(Vec3(1, 2, 3), Vec3(1, 2, -7), Vec3(0, 1, 0), 50.0f);
    const CameraRays pinhole(camera, 160, 90);
    camera.aperture_radius = 0.25f;
    camera.focus_distance = 4.0f;
    const CameraRays lens(camera, 160, 90);
    EXPECT_TRUE(lens.uses_lens());
    EXPECT_FALSE(pinhole.uses_lens());
    for (Vec2 film : {Vec2(80, 45), Vec2(3.5f, 7.25f), Vec2(150, 80)}) {
        const Ray centre = pinhole.generate(film);
        // Where the pinhole ray crosses the plane z = 3 − 4 (the view looks down −z).
        const Vec3 focus = centre.origin + centre.direction * (4.0f / -centre.direction.z);
        float widest = 0.0f;
        for (Vec2 u : {Vec2(0.1f, 0.2f), Vec2(0.9f, 0.5f), Vec2(0.5f, 0.99f), Vec2(0.3f, 0.7f)}) {
            const Ray r = lens.generate(film, u);
            widest = std::max(widest, glm::length(r.origin - camera.eye()));
            EXPECT_LE(glm::length(r.origin - camera.eye()), 0.25f + 1e-6f);
            EXPECT_NEAR(r.origin.z, 3.0f, 1e-6f);  // on the lens plane
            const Vec3 at = r.origin + r.direction * ((focus.z - r.origin.z) / r.direction.z);
            EXPECT_NEAR(glm::length(at - focus), 0.0f, 1e-4f);
        }
        EXPECT_GT(widest, 0.1f);
        // The lens centre is the pinhole.
        EXPECT_EQ(lens.generate(film, Vec2(0.5f)).origin, centre.origin);
    }
}

// Orthographic rays are parallel to the view direction and start on the near plane, spread
// over ortho_height (and its width by the image's shape).
TEST(CameraRays, OrthographicRaysAreParallel) {
    Camera camera = Camera::look_at(Vec3(0, 0, 10), Vec3(0), Vec3(0, 1, 0), 45.0f);
    camera.projection = Projection::kOrthographic;
    camera.ortho_height = 4.0f;
    camera.near_clip = 1.0f;
    const CameraRays rays(camera, 200, 100);
    const Ray corner = rays.generate(Vec2(0, 0)), centre = rays.generate(Vec2(100, 50));
    expect_direction(corner.direction, Vec3(0, 0, -1));
    expect_direction(centre.direction, Vec3(0, 0, -1));
    EXPECT_NEAR(corner.origin.x, -4.0f, 1e-4f);  // half the width: 2 × aspect 2
    EXPECT_NEAR(corner.origin.y, 2.0f, 1e-4f);
    EXPECT_NEAR(corner.origin.z, 9.0f, 1e-4f);
    EXPECT_NEAR(centre.origin.x, 0.0f, 1e-4f);
}

// Equirectangular: the centre looks forward, a quarter of the width to the right is 90° to the
// right, the top row straight up; every ray leaves the eye.
TEST(CameraRays, EquirectangularCoversTheSphere) {
    Camera camera = Camera::look_at(Vec3(1, 1, 1), Vec3(1, 1, 0), Vec3(0, 1, 0), 45.0f);
    camera.projection = Projection::kEquirectangular;
    const CameraRays rays(camera, 400, 200);
    expect_direction(rays.generate(Vec2(200, 100)).direction, Vec3(0, 0, -1));
    expect_direction(rays.generate(Vec2(300, 100)).direction, Vec3(1, 0, 0));
    expect_direction(rays.generate(Vec2(100, 100)).direction, Vec3(-1, 0, 0));
    expect_direction(rays.generate(Vec2(0, 100)).direction, Vec3(0, 0, 1));
    expect_direction(rays.generate(Vec2(200, 0)).direction, Vec3(0, 1, 0));
    EXPECT_EQ(rays.generate(Vec2(17, 33)).origin, Vec3(1, 1, 1));
}

}  // namespace
}  // namespace glint
