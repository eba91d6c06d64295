#include <gtest/gtest.h>

#include "render/renderer.h"
#include "support/test_support.h"

// Textures in the rasterizer's lit shaders.

namespace glint {
namespace {

// A box face filling the view, lit straight on by a directional light, with an 8 × 8 checker
// of black and white texels: the light is the same everywhere, so every lit shader shows the
// light times the texture.
test::SceneJob checker_box(const char* shading) {
    test::SceneJob job = test::scene_from_json(std::string(R"({
        "render": {"width": 64, "height": 64, "integrator": "raster", "shading": ")") +
                                               shading + R"("},
        "camera": {"eye": [0.5, 0.5, 3], "look_at": [0.5, 0.5, 0], "fov": 18},
        "materials": {"m": {"base_color": [0.8, 0.8, 0.8]}},
        "lights": [{"type": "directional", "direction": [0, 0, -1], "intensity": 0.9}],
        "objects": [{"type": "box", "min": [0, 0, -1], "max": [1, 1, 0], "material": "m"}]})");
    Texture checker;
    checker.width = checker.height = 8;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) checker.texels.push_back(Vec4(Vec3(float((x + y) % 2)), 1));
    job.textures.push_back(checker);
    for (Material& m : job.materials) m.base_color_map.texture = 0;
    return job;
}

// Fixed-function GL modulates the interpolated colour by the texture at every fragment; the
// Gouraud shader sampled the texture at the vertices only, and a face of two triangles lost it.
TEST(RasterTextures, GouraudTexturesEveryPixelAsPhongDoes) {
    const Image gouraud = test::render(checker_box("gouraud"), 0, nullptr);
    const Image phong = test::render(checker_box("phong"), 0, nullptr);
    int dark = 0, bright = 0;
    for (size_t i = 0; i < gouraud.pixels.size(); ++i) {
        EXPECT_NEAR(gouraud.pixels[i].x, phong.pixels[i].x, 1e-3f) << i;
        dark += gouraud.pixels[i].x < 0.2f;
        bright += gouraud.pixels[i].x > 0.5f;
    }
    // The checker shows (bilinearly magnified, 8 pixels a texel): a tenth of the face near
    // black, a tenth near the lit 0.72; one colour per vertex would have been 0.36 everywhere.
    EXPECT_GT(dark, int(gouraud.pixels.size()) / 10);
    EXPECT_GT(bright, int(gouraud.pixels.size()) / 10);
}

}  // namespace
}  // namespace glint
