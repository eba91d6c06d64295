#include <gtest/gtest.h>

#include "accel/accelerator.h"
#include "render/renderer.h"
#include "support/test_support.h"
#include "viewer/fly_camera.h"
#include "viewer/viewer_session.h"
#include "visibility/camera_path.h"
#include "visibility/level_generator.h"

namespace glint {
namespace {

using test::scene_from_json;

InputEvent key_down(const char* key) { return {.type = InputEvent::Type::kKeyDown, .key = key}; }
InputEvent key_up(const char* key) { return {.type = InputEvent::Type::kKeyUp, .key = key}; }

void press(ViewerSession& session, const char* key) {
    session.handle(key_down(key));
    session.handle(key_up(key));
}

// A 10-room generated level (linear fog, zones, portals, a camera path) at 160 × 90.
struct Level {
    test::SceneJob job = scene_from_json(generate_level(10, 1).dump());
    ViewerSession session{Scene(job), with_size(job.settings), ViewerStart{}};

    static RenderSettings with_size(RenderSettings s) {
        s.width = 160;
        s.height = 90;
        return s;
    }
};

bool same_pixels(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}

TEST(FlyCamera, ReproducesTheLookAtCameraItWasBuiltFrom) {
    Camera start = Camera::look_at({1, 2, 3}, {4, 1, -2}, {0, 1, 0}, 50.0f);
    start.near_clip = 0.05f;
    start.far_clip = 500.0f;
    FlyCamera fly(start);
    EXPECT_LT(glm::length(fly.forward() - glm::normalize(Vec3(3, -1, -5))), 1e-6f);
    EXPECT_FALSE(fly.moved());
    EXPECT_EQ(fly.camera().world_from_view, start.world_from_view);  // the start as it was
    fly.move(0.0f, 0.0f, 0.0f, false);
    EXPECT_FALSE(fly.moved());
    fly.turn(0.01f, 0.0f);
    EXPECT_TRUE(fly.moved());
    const Camera back = fly.camera();
    EXPECT_EQ(back.near_clip, 0.05f);
    EXPECT_EQ(back.far_clip, 500.0f);
    EXPECT_EQ(back.vertical_fov_degrees, 50.0f);
    // What `glint render --eye E --look-at T --up 0,1,0` builds from the printed numbers.
    EXPECT_EQ(back.world_from_view,
              Camera::look_at(fly.eye(), fly.target(), {0, 1, 0}, 50.0f).world_from_view);
}

TEST(FlyCamera, WalkingKeepsTheHeightAndThePitchStopsShortOfVertical) {
    FlyCamera fly(Camera::look_at({0, 1, 0}, {0, 0, -1}, {0, 1, 0}, 60.0f));
    fly.move(0.0f, 0.0f, 2.0f, true);
    EXPECT_FLOAT_EQ(fly.eye().y, 1.0f);
    EXPECT_NEAR(fly.eye().z, -2.0f, 1e-6f);
    fly.move(0.0f, 0.0f, 2.0f, false);  // flying follows the view down
    EXPECT_LT(fly.eye().y, 1.0f);
    fly.turn(0.0f, 10.0f);
    EXPECT_LT(fly.forward().y, 1.0f);
    EXPECT_GT(fly.forward().y, 0.99f);
    fly.turn(float(M_PI) / 2, 0.0f);  // a quarter turn to the right of −z is +x
    fly.turn(0.0f, -10.0f);
    fly.turn(0.0f, 1.55f);
    EXPECT_NEAR(fly.forward().x, 1.0f, 1e-5f);
}

TEST(ViewerSession, FirstFrameIsTheRenderOfTheSceneCamera) {
    Level level;
    const ViewFrame& frame = level.session.advance(0.0);
    ASSERT_TRUE(frame.cull);
    test::SceneJob job = level.job;
    job.settings = Level::with_size(job.settings);
    EXPECT_TRUE(same_pixels(*frame.image, render(job, job.settings)));
}

TEST(ViewerSession, SwitchesDoWhatTheySay) {
    Level level;
    ViewerSession& s = level.session;
    const Image phong = *s.advance(0.0).image;
    const uint64_t drawn_all = s.last_frame().cull->triangles_drawn;

    press(s, "c");                                  // all → none
    EXPECT_EQ(s.settings().cull, CullLevel::kAll);  // applied with the next frame
    s.advance(0.0);
    EXPECT_EQ(s.settings().cull, CullLevel::kNone);
    EXPECT_GT(s.last_frame().cull->triangles_drawn, drawn_all);
    EXPECT_EQ(s.last_frame().cull->frustum.objects_culled, 0u);
    EXPECT_TRUE(same_pixels(*s.last_frame().image, phong));  // culling is conservative

    press(s, "f");
    s.advance(0.0);
    EXPECT_FALSE(s.scene().fog.enabled());
    EXPECT_FALSE(same_pixels(*s.last_frame().image, phong));
    press(s, "f");
    press(s, "v");  // pixel → vertex
    s.advance(0.0);
    EXPECT_EQ(s.scene().fog.evaluation, FogEvaluation::kVertex);

    press(s, "o");
    s.advance(0.0);
    EXPECT_TRUE(s.settings().level_overlay);
    const Image overlaid = *s.last_frame().image;
    press(s, "o");
    s.advance(0.0);
    EXPECT_FALSE(same_pixels(overlaid, *s.last_frame().image));

    press(s, "2");
    s.advance(0.0);
    EXPECT_EQ(s.settings().shading, RasterShading::kGouraud);
    press(s, "-");
    s.advance(0.0);
    EXPECT_EQ(s.settings().width, 120);
    EXPECT_EQ(s.settings().height, 68);  // 67.5 rounded
    press(s, "=");
    press(s, "0");
    s.advance(0.0);
    EXPECT_EQ(s.settings().method, Method::kDepth);
    EXPECT_EQ(s.last_frame().image->content, ImageContent::kDepth);
    EXPECT_FALSE(s.last_frame().cull);
    press(s, "tab");  // wraps to the first mode
    s.advance(0.0);
    EXPECT_EQ(s.settings().method, Method::kRaster);
    press(s, "escape");
    EXPECT_TRUE(s.quit_requested());
}

TEST(ViewerSession, ProgressivePassesAccumulateUntilTheCameraMoves) {
    Level level;
    ViewerSession& s = level.session;
    press(s, "5");  // raycast: passes of one sample
    press(s, "[");
    EXPECT_EQ(s.state().spp, 128);
    for (int i = 1; i <= 3; ++i) EXPECT_EQ(s.advance(0.1).passes, uint32_t(i));
    s.handle(key_down("w"));
    EXPECT_EQ(s.advance(0.1).passes, 1u);
    s.handle(key_up("w"));
    EXPECT_EQ(s.advance(0.1).passes, 2u);  // still since the last frame
    EXPECT_EQ(s.advance(0.1).passes, 3u);
    // The image equals `glint render --spp 3` from the same camera.
    test::SceneJob job = level.job;
    job.camera = s.scene().camera;
    job.settings = s.settings();
    job.settings.samples_per_pixel = 3;
    EXPECT_TRUE(same_pixels(*s.last_frame().image, render(job, job.settings)));
}

// A raster view with spp > 1 supersamples while the camera is still, one frame of the pattern
// at a time, and ends on the image of `glint render --spp N`; moving starts it over.
TEST(ViewerSession, RasterSupersamplesAccumulateUntilTheCameraMoves) {
    test::SceneJob job = scene_from_json(generate_level(10, 1).dump());
    RenderSettings settings = Level::with_size(job.settings);
    settings.samples_per_pixel = 4;
    ViewerSession s{Scene(job), settings, ViewerStart{}};
    for (int i = 1; i <= 2; ++i) EXPECT_EQ(s.advance(0.1).passes, uint32_t(i));
    s.handle(key_down("w"));
    EXPECT_EQ(s.advance(0.1).passes, 1u);
    s.handle(key_up("w"));
    for (int i = 2; i <= 4; ++i) EXPECT_EQ(s.advance(0.1).passes, uint32_t(i));
    EXPECT_TRUE(s.last_frame().converged);
    EXPECT_EQ(s.advance(0.1).passes, 4u);  // converged: no more frames
    job.camera = s.scene().camera;
    job.settings = s.settings();
    EXPECT_EQ(job.settings.samples_per_pixel, 4);
    EXPECT_TRUE(same_pixels(*s.last_frame().image, render(job, job.settings)));
    EXPECT_NE(s.render_command("x.png").find("--spp 4"), std::string::npos);
}

TEST(ViewerSession, KeysMoveTheCameraBySpeedAndTime) {
    Level level;
    ViewerSession& s = level.session;
    s.advance(0.0);
    const Vec3 start = s.scene().camera.eye();
    const float speed = s.speed();
    s.handle({.type = InputEvent::Type::kWheel, .dy = 2.0f});
    EXPECT_FLOAT_EQ(s.speed(), speed * 1.5625f);
    s.handle(key_down("e"));  // up
    s.advance(0.5);
    EXPECT_NEAR(s.scene().camera.eye().y - start.y, 0.5f * s.speed(), 1e-4f);
    s.handle(key_up("e"));
    s.handle({.type = InputEvent::Type::kMouseMotion, .dx = 100.0f, .looking = true});
    s.handle({.type = InputEvent::Type::kMouseMotion, .dx = 100.0f});  // no button: no look
    const Vec3 before = FlyCamera(s.scene().camera).forward();
    s.advance(0.0);
    const Vec3 after = FlyCamera(s.scene().camera).forward();
    EXPECT_NEAR(std::acos(glm::dot(before, after)), 0.25f, 1e-4f);
}

TEST(ViewerSession, WalkModeKeepsTheEyeAtEyeHeightOverTheFloor) {
    Level level;
    ViewerSession& s = level.session;
    s.handle(key_down("e"));
    s.advance(1.0);  // fly up
    s.handle(key_up("e"));
    press(s, "l");
    s.advance(0.0);
    const Vec3 eye = s.scene().camera.eye();
    Hit floor;
    ASSERT_TRUE(make_accelerator(s.scene(), AcceleratorKind::kBvh)
                    ->intersect({eye, Vec3(0, -1, 0)}, floor));
    EXPECT_NEAR(eye.y - floor.position.y, 1.7f, 1e-4f);
}

TEST(ViewerSession, PlayingThePathEndsOnItsLastCamera) {
    Level level;
    ViewerSession& s = level.session;
    press(s, "p");
    EXPECT_TRUE(s.state().playing);
    for (int i = 0; i < 200 && s.state().playing; ++i) s.advance(0.1);
    EXPECT_FALSE(s.state().playing);
    const Camera end = camera_on_path(s.scene(), 1.0f);
    EXPECT_LT(glm::length(s.scene().camera.eye() - end.eye()), 1e-4f);
}

TEST(ViewerSession, AZeroSizedViewportKeepsTheLastSize) {
    Level level;
    ViewerSession& s = level.session;
    s.handle({.type = InputEvent::Type::kResize, .width = 0, .height = 0});
    s.advance(0.0);
    EXPECT_EQ(s.last_frame().image->width, 160);
    s.handle({.type = InputEvent::Type::kResize, .width = 33, .height = 1});
    s.advance(0.0);
    EXPECT_EQ(s.last_frame().image->width, 33);
    EXPECT_EQ(s.last_frame().image->height, 1);
}

TEST(ViewerSession, TheRenderCommandNamesEverySwitch) {
    Level level;
    ViewerSession& s = level.session;
    press(s, "c");
    press(s, "o");
    press(s, "f");
    s.advance(0.0);
    const std::string line = s.render_command("out dir/shot.png");
    EXPECT_NE(line.find("--integrator raster --shading phong --cull none --overlay"),
              std::string::npos)
        << line;
    EXPECT_NE(line.find("--no-fog"), std::string::npos) << line;
    EXPECT_NE(line.find("--width 160 --height 90"), std::string::npos) << line;
    EXPECT_NE(line.find("-o 'out dir/shot.png'"), std::string::npos) << line;
}

}  // namespace
}  // namespace glint
