#include "io/scene_loader.h"

#include <gtest/gtest.h>

#include "support/cli_run.h"
#include "support/test_support.h"

// The camera a scene without one gets.

namespace glint {
namespace {

// Every corner of the bounds inside the view, in front of the near plane.
void expect_in_view(const Camera& camera, const Bounds3& b, float aspect) {
    const Mat4 clip_from_world = camera.clip_from_view(aspect) * camera.view_from_world();
    for (int k = 0; k < 8; ++k) {
        const Vec3 p(k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y,
                     k & 4 ? b.max.z : b.min.z);
        const Vec4 c = clip_from_world * Vec4(p, 1.0f);
        EXPECT_GT(c.w, 0.0f) << k;
        EXPECT_LE(std::abs(c.x), c.w) << k;
        EXPECT_LE(std::abs(c.y), c.w) << k;
    }
}

// A closed object is seen from a three-quarter view above (three faces of a box), not dead-on.
TEST(FramingCamera, AClosedObjectIsSeenFromAThreeQuarterViewAbove) {
    test::TempDir dir;
    const std::string cube = dir.file("cube.obj",
                                      "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nv 0 0 3\nv 2 0 3\n"
                                      "v 2 1 3\nv 0 1 3\n"
                                      "f 1 4 3 2\nf 5 6 7 8\nf 1 5 8 4\nf 2 3 7 6\nf 4 8 7 3\n"
                                      "f 1 2 6 5\n");
    Diagnostics diagnostics;
    const Scene scene = load_scene(cube, diagnostics);
    const Vec3 from = glm::normalize(scene.camera.eye() - Vec3(1, 0.5f, 1.5f));
    EXPECT_NEAR(from.y, 0.5f, 1e-4f);  // 30° above
    EXPECT_GT(from.x, 0.5f);           // and round from +z towards +x
    EXPECT_GT(from.z, 0.5f);
    expect_in_view(scene.camera, scene.finite_bounds(), 1.0f);
}

// A Cornell box is seen through its open side, level with its centre.
TEST(FramingCamera, ARoomIsSeenThroughItsOpening) {
    GLINT_REQUIRE_SHARED();
    Diagnostics diagnostics;
    const Scene scene = load_scene(test::cornell_obj(), diagnostics);
    const Bounds3 b = scene.finite_bounds();
    const Vec3 from = scene.camera.eye() - b.center();
    EXPECT_LT(from.z, 0.0f);  // the box is open towards −z
    EXPECT_NEAR(from.x, 0.0f, 1e-3f * glm::length(b.extent()));
    EXPECT_NEAR(from.y, 0.0f, 1e-3f * glm::length(b.extent()));
    expect_in_view(scene.camera, b, 1.0f);
}

// A model without any light (most glTF samples) renders lit by a white sky, with one warning,
// instead of black; a scene with a light of any kind is left as it is.
TEST(DefaultSky, ASceneWithoutAnyLightGetsAWhiteSkyAndAWarning) {
    test::TempDir dir;
    const std::string triangle = dir.file("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    Diagnostics diagnostics;
    const Scene unlit = load_scene(triangle, diagnostics);
    EXPECT_EQ(unlit.background, Color(1.0f));
    EXPECT_EQ(unlit.ambient_light, Color(1.0f));
    ASSERT_EQ(diagnostics.warnings.size(), 1u);
    EXPECT_NE(diagnostics.warnings[0].find("t.obj: no light"), std::string::npos);
    EXPECT_NE(diagnostics.warnings[0].find("uniform white sky"), std::string::npos);

    const std::string lit = dir.file("lit.json", R"({"objects": [{"type": "sphere"}],
            "lights": [{"type": "point", "position": [0, 3, 0], "intensity": 1}]})");
    Diagnostics quiet;
    EXPECT_EQ(load_scene(lit, quiet).background, Color(0.0f));
    EXPECT_TRUE(quiet.warnings.empty());
    const std::string sky =
        dir.file("sky.json",
                 R"({"render": {"background": [0.2, 0.3, 0.5]}, "objects": [{"type": "sphere"}]})");
    EXPECT_EQ(load_scene(sky, quiet).ambient_light, Color(0.0f));  // the user's own sky
    EXPECT_TRUE(quiet.warnings.empty());
}

}  // namespace
}  // namespace glint
