#include "trace/progressive_renderer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "accel/accelerator.h"
#include "film/partial_film.h"
#include "render/renderer.h"
#include "support/test_support.h"

namespace glint {
namespace {

test::SceneJob small_room(const std::string& integrator) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 20, "height": 16, "spp": 9, "max_depth": 4, "seed": 5},
        "camera": {"eye": [0, 1, 3], "look_at": [0, 0.8, 0], "fov": 60},
        "materials": {"light": {"emission": [4, 4, 4]}, "metal": {"metallic": 1, "roughness": 0.3}},
        "objects": [
            {"type": "polygon", "vertices": [[-2, 0, 2], [2, 0, 2], [2, 0, -2], [-2, 0, -2]]},
            {"type": "polygon", "material": "light", "vertices": [[-1, 2, -1], [1, 2, -1], [1, 2, 1], [-1, 2, 1]]},
            {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "metal"}]})");
    scene.settings.method = parse_method(integrator, "", "");
    return scene;
}

bool same_pixels(const Image& a, const Image& b) {
    return a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Color)) == 0;
}

// Every ray method renders through the one pass loop, so the classic ones resume exactly too.
TEST(ProgressiveRender, ResumedRenderIsBitIdenticalToAnUninterruptedOne) {
    for (const char* integrator : {"path", "light", "whitted", "raycast"}) {
        SCOPED_TRACE(integrator);
        test::SceneJob scene = small_room(integrator);
        Image uninterrupted = render(scene, 0, nullptr);

        test::TempDir dir;
        ProgressiveOptions options;
        options.checkpoint_path = (dir.path() / "room.checkpoint").string();
        int passes = 0;
        options.stop_requested = [&] { return ++passes == 4; };  // "Ctrl-C" after pass 4
        RenderStatus status;
        Image partial = render(scene, 2, nullptr, AcceleratorKind::kBvh, options, &status);
        EXPECT_FALSE(status.complete);
        EXPECT_EQ(status.done, "4 of 9 passes");
        EXPECT_FALSE(same_pixels(partial, uninterrupted));

        ProgressiveOptions resume;
        resume.checkpoint_path = options.checkpoint_path;
        resume.resume = true;
        Image resumed = render(scene, 1, nullptr, AcceleratorKind::kBvh, resume, &status);
        EXPECT_TRUE(status.complete);
        EXPECT_EQ(status.done, "9 of 9 passes");
        EXPECT_TRUE(same_pixels(resumed, uninterrupted));
    }
}

// A finished render's checkpoint can be resumed with more samples: the same as rendering them
// all at once.
TEST(ProgressiveRender, ResumingWithMoreSamplesExtendsTheRender) {
    test::SceneJob scene = small_room("path");
    test::TempDir dir;
    ProgressiveOptions options;
    options.checkpoint_path = (dir.path() / "room.checkpoint").string();
    options.checkpoint_every = 0.0;
    render(scene, 0, nullptr, AcceleratorKind::kBvh, options);
    scene.settings.samples_per_pixel = 13;
    options.resume = true;
    Image extended = render(scene, 0, nullptr, AcceleratorKind::kBvh, options);
    EXPECT_TRUE(same_pixels(extended, render(scene, 0, nullptr)));
}

TEST(ProgressiveRender, CheckpointsOfOtherRendersOrDamagedOnesAreRefused) {
    test::SceneJob scene = small_room("path");
    test::TempDir dir;
    ProgressiveOptions options;
    options.checkpoint_path = (dir.path() / "room.checkpoint").string();
    render(scene, 0, nullptr, AcceleratorKind::kBvh, options);
    options.resume = true;
    test::SceneJob other = scene;
    other.settings.seed = 6;
    EXPECT_NE(test::input_error_of([&] {
                  render(other, 0, nullptr, AcceleratorKind::kBvh, options);
              }).find("another scene or with other settings"),
              std::string::npos);
    other = scene;
    other.materials[1].emission = Color(5.0f);
    EXPECT_NE(test::input_error_of([&] {
                  render(other, 0, nullptr, AcceleratorKind::kBvh, options);
              }).find("another scene"),
              std::string::npos);
    std::filesystem::resize_file(options.checkpoint_path, 100);
    EXPECT_NE(test::input_error_of([&] {
                  render(scene, 0, nullptr, AcceleratorKind::kBvh, options);
              }).find("damaged film"),
              std::string::npos);
    std::ofstream(options.checkpoint_path) << "not a checkpoint at all";
    EXPECT_NE(test::input_error_of([&] {
                  render(scene, 0, nullptr, AcceleratorKind::kBvh, options);
              }).find("not a glint film"),
              std::string::npos);
    options.checkpoint_path = (dir.path() / "missing.checkpoint").string();
    std::string missing =
        test::input_error_of([&] { render(scene, 0, nullptr, AcceleratorKind::kBvh, options); });
    EXPECT_NE(missing.find("missing.checkpoint"), std::string::npos);
    EXPECT_NE(missing.find("no checkpoint"), std::string::npos);
}

TEST(ProgressiveRender, PreviewsShowTheRunningImage) {
    test::SceneJob scene = small_room("path");
    ProgressiveOptions options;
    options.preview_every = 0.0;
    int previews = 0;
    Image last;
    options.preview = [&](const Image& image) {
        ++previews;
        last = image;
    };
    Image final_image = render(scene, 0, nullptr, AcceleratorKind::kBvh, options);
    EXPECT_EQ(previews, 9);
    EXPECT_TRUE(same_pixels(last, final_image));
}

}  // namespace
}  // namespace glint
