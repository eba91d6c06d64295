#include <gtest/gtest.h>

#include "visibility/camera_path.h"

namespace glint {
namespace {

TEST(CameraPath, PassesThroughItsPointsEvenlyAndLooksUpAStairwell) {
    Scene scene;
    scene.level.camera_path = {{Vec3(0, 1, 0), Vec3(1, 1, 0)},
                               {Vec3(4, 1, 0), Vec3(4, 5, 0)},  // looking straight up
                               {Vec3(4, 3, 0), Vec3(5, 3, 0)}};
    auto eye = [&](float t) { return camera_on_path(scene, t).eye(); };
    EXPECT_EQ(eye(0.0f), Vec3(0, 1, 0));
    EXPECT_EQ(eye(0.5f), Vec3(4, 1, 0));
    EXPECT_EQ(eye(1.0f), Vec3(4, 3, 0));
    EXPECT_NEAR(eye(0.25f).x, 2.0f, 1e-5f);
    Camera up = camera_on_path(scene, 0.5f);
    Vec3 forward = -Vec3(up.world_from_view[2]);
    EXPECT_NEAR(forward.y, 1.0f, 1e-5f);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(up.world_from_view[c][r]));
}

}  // namespace
}  // namespace glint
