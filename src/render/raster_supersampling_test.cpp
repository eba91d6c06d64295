#include <gtest/gtest.h>

#include <cstdio>

#include "support/test_support.h"

// `--spp` in raster: the mean of frames that sample each pixel at the points of a stratified
// pattern, in linear light — the box-filtered pixel the ray tracer converges to; and `--msaa`,
// coverage and depth at several points of one frame.

namespace glint {
namespace {

// A glowing square turned 20° in the image plane: its edges cross pixels at every coverage.
test::SceneJob square(const char* integrator, int spp, int msaa = 1) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 48, "height": 36, "filter": "box"},
        "camera": {"eye": [0, 0, 4], "look_at": [0, 0, 0], "fov": 40},
        "objects": [{"type": "polygon", "vertices": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]],
                     "material": {"diffuse": [0, 0, 0], "emission": [0.9, 0.6, 0.3]},
                     "transform": {"rotate": {"axis": [0, 0, 1], "degrees": 20}}}]})");
    scene.settings.method = parse_method(integrator, "", "");
    scene.settings.samples_per_pixel = spp;
    scene.settings.msaa = msaa;
    return scene;
}

struct Errors {
    double edge_mean = 0.0, worst = 0.0;
};

// Against the traced reference, over the pixels the square's outline crosses (partly covered in
// the reference) and over all.
Errors errors(const Image& reference, const Image& image) {
    Errors e;
    int edges = 0;
    const float full = reference.at(reference.width / 2, reference.height / 2).x;
    for (size_t i = 0; i < reference.pixels.size(); ++i) {
        const double d = std::abs(double(image.pixels[i].x) - double(reference.pixels[i].x));
        e.worst = std::max(e.worst, d);
        const float r = reference.pixels[i].x;
        if (r > 0.05f * full && r < 0.95f * full) {
            e.edge_mean += d;
            ++edges;
        }
    }
    EXPECT_GT(edges, 40);
    e.edge_mean /= std::max(1, edges);
    return e;
}

TEST(RasterSupersampling, SppAntiAliasesEdgesAsTheRayTracersBoxFilter) {
    const Image reference = test::render(square("raycast", 1024), 0, nullptr);
    const Errors one = errors(reference, test::render(square("raster", 1), 0, nullptr));
    const Errors many = errors(reference, test::render(square("raster", 64), 0, nullptr));
    // One sample puts an edge pixel wholly in or out.
    EXPECT_GT(one.edge_mean, 0.1);
    EXPECT_LT(many.edge_mean, 0.1 * one.edge_mean);
    EXPECT_LT(many.worst, 0.05);
}

// Multisampling's edges against the same reference, and against supersampling with as many
// samples: its patterns are rotated grids, which a Sobol pattern of 4 or 8 points matches.
TEST(RasterSupersampling, MsaaAntiAliasesEdgesAsWellAsSupersamplesOfTheSameCount) {
    const Image reference = test::render(square("raycast", 1024), 0, nullptr);
    const Errors one = errors(reference, test::render(square("raster", 1), 0, nullptr));
    for (int samples : {4, 8}) {
        SCOPED_TRACE(samples);
        const Errors msaa =
            errors(reference, test::render(square("raster", 1, samples), 0, nullptr));
        const Errors ssaa = errors(reference, test::render(square("raster", samples), 0, nullptr));
        std::printf("edge error: msaa %d %.4f, spp %d %.4f, one sample %.4f\n", samples,
                    msaa.edge_mean, samples, ssaa.edge_mean, one.edge_mean);
        EXPECT_LT(msaa.edge_mean, (samples == 4 ? 0.45 : 0.3) * one.edge_mean);
        EXPECT_LT(msaa.edge_mean, 1.5 * ssaa.edge_mean);
    }
}

TEST(RasterSupersampling, TheSameOnAnyThreadCount) {
    for (const test::SceneJob& scene : {square("raster", 16), square("raster", 2, 8)})
        EXPECT_EQ(test::render(scene, 1, nullptr).pixels, test::render(scene, 2, nullptr).pixels);
}

}  // namespace
}  // namespace glint
