#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "io/environment_map.h"
#include "io/gltf_loader.h"
#include "io/scene_loader.h"
#include "support/test_support.h"

// The Khronos test models that show a pass or a fail in the picture itself: the marks their
// READMEs describe (green check marks, red or coloured X's, an arrow's marker, uniform unlit
// colours, level horizons) are counted in glint's renders, by the rasterizer and a ray tracer.

namespace glint {
namespace {

using test::SceneJob;

SceneJob sample(const std::string& relative, const std::string& integrator, int width, int height,
                int spp = 1) {
    Diagnostics diagnostics;
    SceneJob job(load_scene((test::assets_dir() / "gltf/khronos-sample-models" / relative).string(),
                            diagnostics));
    job.settings.method = parse_method(integrator, "", "");
    job.settings.width = width;
    job.settings.height = height;
    job.settings.samples_per_pixel = spp;
    return job;
}

// sRGB-encoded 0–255 values of a linear pixel, for thresholds one can read off a picture.
Vec3 srgb255(Color linear) {
    auto encode = [](float v) {
        v = std::clamp(v, 0.0f, 1.0f);
        return 255.0f * (v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f);
    };
    return Vec3(encode(linear.x), encode(linear.y), encode(linear.z));
}

size_t count_pixels(const Image& image, const std::function<bool(Vec3)>& is, int x0 = 0,
                    int x1 = -1) {
    if (x1 < 0) x1 = image.width;
    size_t n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = x0; x < x1; ++x) n += is(srgb255(image.at(x, y)));
    return n;
}

bool red_mark(Vec3 c) { return c.x > 150 && c.y < 90 && c.z < 90; }
bool green_mark(Vec3 c) { return c.y > 120 && c.x < 90 && c.z < 90; }

const char* const kIntegrators[] = {"raster", "raycast"};

TEST(GltfMarkers, TextureSettingsTestShowsOnlyGreenChecks) {
    GLINT_REQUIRE_SHARED();
    for (const char* integrator : kIntegrators) {
        SCOPED_TRACE(integrator);
        Image image = test::render(
            sample("TextureSettingsTest/glTF/TextureSettingsTest.gltf", integrator, 400, 300), 0,
            nullptr);
        // Sixteen green marks (two solid boxes for clamp) and no red X: wrap modes followed,
        // single-sided faces culled.
        EXPECT_EQ(count_pixels(image, red_mark), 0u);
        EXPECT_GT(count_pixels(image, green_mark), 1000u);
    }
}

TEST(GltfMarkers, VertexColorTestZeroesTheOtherChannels) {
    GLINT_REQUIRE_SHARED();
    for (const char* integrator : kIntegrators) {
        SCOPED_TRACE(integrator);
        Image image = test::render(
            sample("VertexColorTest/glTF/VertexColorTest.gltf", integrator, 400, 300), 0, nullptr);
        // Ignored vertex colours leave cyan, magenta and yellow X's over the checks.
        auto two_channels = [](Vec3 c) {
            int high = (c.x > 120) + (c.y > 120) + (c.z > 120),
                low = (c.x < 60) + (c.y < 60) + (c.z < 60);
            return high == 2 && low == 1;
        };
        EXPECT_LT(count_pixels(image, two_channels), 10u);
        EXPECT_GT(count_pixels(image, [](Vec3 c) { return c.x > 150 && c.y < 60 && c.z < 60; }),
                  200u);  // the red check, shown twice
    }
}

TEST(GltfMarkers, AlphaBlendModeTestShowsNoRedX) {
    GLINT_REQUIRE_SHARED();
    for (auto [integrator, spp] : {std::pair{"raster", 1}, std::pair{"path", 16}}) {
        SCOPED_TRACE(integrator);
        SceneJob job =
            sample("AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf", integrator, 450, 150, spp);
        job.camera = Camera::look_at(Vec3(0, 1.2f, 5.5f), Vec3(0, 1.0f, 0), Vec3(0, 1, 0), 30.0f);
        Image image = test::render(job, 0, nullptr);
        // A red X next to OPAQUE (alpha used where it must not be) or BLEND (not blended), and
        // the cut-off bars at the wrong heights, show red; the passes show green checks.
        EXPECT_LT(count_pixels(image, red_mark), 5u);
        EXPECT_GT(count_pixels(image, green_mark), 30u);
    }
}

TEST(GltfMarkers, UnlitTestIsTwoFlatColoursInEveryIntegrator) {
    GLINT_REQUIRE_SHARED();
    // `light` shows unlit surfaces through its camera pass: no light path can (they reflect
    // nothing), so it used to leave them black.
    for (auto [integrator, spp] : {std::pair{"raster", 1}, std::pair{"raycast", 1},
                                   std::pair{"path", 4}, std::pair{"light", 4}}) {
        SCOPED_TRACE(integrator);
        Image image = test::render(
            sample("UnlitTest/glTF/UnlitTest.gltf", integrator, 160, 120, spp), 0, nullptr);
        // #FF7F00 and #007FFF exactly wherever a pixel is covered by one object only.
        auto near = [](Vec3 c, Vec3 expected) { return glm::length(c - expected) < 3.0f; };
        size_t orange = count_pixels(image, [&](Vec3 c) { return near(c, Vec3(255, 127, 0)); });
        size_t blue = count_pixels(image, [&](Vec3 c) { return near(c, Vec3(0, 127, 255)); });
        size_t shaded = count_pixels(image, [&](Vec3 c) {
            bool orange_ish = c.x > 100 && c.z<40, blue_ish = c.z> 100 && c.x < 40;
            return (orange_ish && !near(c, Vec3(255, 127, 0))) ||
                   (blue_ish && !near(c, Vec3(0, 127, 255)));
        });
        EXPECT_GT(orange, 1000u);
        EXPECT_GT(blue, 1000u);
        EXPECT_LT(shaded, (orange + blue) / 20);  // edge pixels only
    }
}

TEST(GltfMarkers, MultiUvTestReadsTheEmissiveTextureThroughTheSecondSet) {
    GLINT_REQUIRE_SHARED();
    for (const char* integrator : kIntegrators) {
        SCOPED_TRACE(integrator);
        // The file's only light is its own emission (the base colour stays black): through set 1
        // the emissive texture shows the glTF logo, through set 0 white "Multiple UVs not
        // supported" text.
        Image image = test::render(
            sample("MultiUVTest/glTF/MultiUVTest.gltf", integrator, 320, 240), 0, nullptr);
        size_t white =
            count_pixels(image, [](Vec3 c) { return c.x > 250 && c.y > 250 && c.z > 250; });
        size_t logo_green =
            count_pixels(image, [](Vec3 c) { return c.y > 150 && c.y > c.x + 30 && c.z < 110; });
        EXPECT_LT(white, 20u);
        EXPECT_GT(logo_green, 100u);
    }
}

TEST(GltfMarkers, TextureTransformTestArrowsPointAtTheGreenMarkers) {
    GLINT_REQUIRE_SHARED();
    Image image = test::render(
        sample("TextureTransformTest/glTF/TextureTransformTest.gltf", "raster", 400, 300), 0,
        nullptr);
    // Offsets: a yellow quad in the top row means one was not applied.
    size_t yellow_top = 0;
    for (int y = 0; y < image.height / 2; ++y)
        for (int x = 0; x < image.width; ++x) {
            Vec3 c = srgb255(image.at(x, y));
            yellow_top += c.x > 200 && c.y > 200 && c.z < 100;
        }
    EXPECT_EQ(yellow_top, 0u);
    // Rotation, the bottom-left quad: the arrow's nearest marker is the green one, not the red
    // (rotated the wrong way) or the yellow (not rotated).
    auto nearest_black = [&](const std::function<bool(Vec3)>& marker) {
        Vec2 sum(0.0f);
        int n = 0;
        for (int y = image.height / 2; y < image.height; ++y)
            for (int x = 0; x < image.width * 2 / 5; ++x)
                if (marker(srgb255(image.at(x, y)))) {
                    sum += Vec2(x, y);
                    ++n;
                }
        if (n == 0) return -1.0f;
        Vec2 centre = sum / float(n);
        float best = 1e9f;
        for (int y = image.height / 2; y < image.height; ++y)
            for (int x = 0; x < image.width * 2 / 5; ++x) {
                Vec3 c = srgb255(image.at(x, y));
                if (c.x < 40 && c.y < 40 && c.z < 40)
                    best = std::min(best, glm::length(Vec2(x, y) - centre));
            }
        return best;
    };
    const float green = nearest_black(green_mark), red = nearest_black(red_mark);
    const float yellow = nearest_black([](Vec3 c) { return c.x > 150 && c.y > 150 && c.z < 100; });
    ASSERT_GT(green, 0.0f);
    EXPECT_LT(green, red);
    EXPECT_LT(green, yellow);
}

TEST(GltfMarkers, NormalTangentTestMappedCellsReflectLikeTheirGeometry) {
    GLINT_REQUIRE_SHARED();
    // Under a sky with a horizon, each normal-mapped cell (right of a pair) reflects as the real
    // geometry beside it (left). With the green channel flipped (the usual mistake) they differ.
    auto difference = [](bool flip_green) {
        SceneJob job = sample("NormalTangentTest/glTF/NormalTangentTest.gltf", "raster", 400, 400);
        Diagnostics diagnostics;
        set_environment_map(job, std::string(GLINT_SOURCE_DIR) + "/scenes/sky.hdr", 1.0f, 0.0f,
                            diagnostics);
        job.ambient_light = Color(0.0f);
        if (flip_green) {
            Texture& normals = job.textures[size_t(job.materials.back().normal_map.texture)];
            for (Vec4& t : normals.texels) t.y = 1.0f - t.y;
        }
        Image image = test::render(job, 0, nullptr);
        // The pairs' centres in this framing (left cell; the right one is 38 pixels on).
        const int columns[] = {86, 181, 276}, rows[] = {90, 138, 185, 232, 280};
        double sum = 0.0;
        int n = 0;
        for (int cx : columns)
            for (int cy : rows)
                for (int y = cy - 10; y <= cy + 10; ++y)
                    for (int x = cx - 10; x <= cx + 10; ++x) {
                        sum += glm::length(srgb255(image.at(x, y)) - srgb255(image.at(x + 38, y)));
                        ++n;
                    }
        return sum / n;
    };
    const double right = difference(false), flipped = difference(true);
    RecordProperty("difference", std::to_string(right));
    RecordProperty("flipped", std::to_string(flipped));
    std::printf("NormalTangentTest: difference %.4f, flipped %.4f\n", right, flipped);
    EXPECT_LT(right, 0.5 * flipped);
}

// AttenuationTest (KHR_materials_volume): blue glass cubes whose colour depends on how much
// glass light crosses. Rows 2–5 reach the same thickness four ways (thicknessFactor, a
// thickness texture, node scale, attenuation distance); the model passes if every column shows
// one shade. The path tracer measures the distance inside, so the rows must agree, and deepen
// from the 0.25 column to the 2.0 one as colour^thickness does.
TEST(GltfMarkers, AttenuationTestColumnsShowOneShadeEach) {
    GLINT_REQUIRE_SHARED();
    SceneJob job = sample("AttenuationTest/glTF/AttenuationTest.gltf", "path", 480, 400, 24);
    const float fov = 24.0f, distance = 40.0f;
    const Vec3 centre(1.25f, 0.0f, 0.0f);
    job.camera = Camera::look_at(centre + Vec3(0, 0, distance), centre, Vec3(0, 1, 0), fov);
    const Image image = test::render(job, 0, nullptr);
    const float half_height = distance * std::tan(glm::radians(fov / 2.0f));
    auto pixel_of = [&](float x, float y) {
        return Vec2(240.0f + (x - centre.x) / half_height * 200.0f,
                    200.0f - (y - centre.y) / half_height * 200.0f);
    };
    // The mean over the middle of a cube's face (a third of its width).
    auto cube_colour = [&](float x, float y, float size) {
        const Vec2 p = pixel_of(x, y);
        const int r = std::max(1, int(size / half_height * 200.0f / 6.0f));
        Color sum(0.0f);
        int n = 0;
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx, ++n) sum += image.at(int(p.x) + dx, int(p.y) + dy);
        return sum / float(n);
    };
    const float columns[] = {-3.5f, -2.0f, 0.0f, 2.5f, 6.0f};
    const float thickness[] = {0.25f, 0.5f, 1.0f, 1.5f, 2.0f};
    const float rows[] = {3.0f, 0.0f, -3.0f, -6.0f};  // thickness, texture, scale, distance
    // Compared by chromaticity (log g/r and b/r): what each cube shows behind it (grid lines or
    // not) changes its brightness, and with it how much of the sky's white reflection is mixed in,
    // by up to 15%; a row that ignored the path inside (node scale read as thickness 1) would be
    // off by 0.5 or more.
    auto chroma = [](Color c) { return Vec2(std::log(c.y / c.x), std::log(c.z / c.x)); };
    float previous_blue_over_red = 0.0f;
    for (int c = 0; c < 5; ++c) {
        const Vec2 reference = chroma(cube_colour(columns[c], rows[0], thickness[c]));
        for (int r = 1; r < 4; ++r) {
            SCOPED_TRACE("column " + std::to_string(thickness[c]) + ", row " +
                         std::to_string(r + 2));
            const Vec2 seen =
                chroma(cube_colour(columns[c], rows[r], r == 3 ? 1.0f : thickness[c]));
            EXPECT_NEAR(seen.x, reference.x, 0.2f);
            EXPECT_NEAR(seen.y, reference.y, 0.2f);
        }
        const float blue_over_red = std::exp(reference.y);
        EXPECT_GT(blue_over_red, previous_blue_over_red * 1.1f) << thickness[c];
        previous_blue_over_red = blue_over_red;
    }
    // Clear glass would be grey (b/r ≈ 1); colour^2 = (0.01, 0.25, 0.81) is diluted by the white
    // reflections of the sky on the faces.
    EXPECT_GT(previous_blue_over_red, 6.0f);
}

// ClearCoatTest (KHR_materials_clearcoat): each row shows a base material, the same with a clear
// coat, and the coat alone over black. The coated sample must show both: the base's colour and
// the coat's reflection, which a renderer without the extension leaves out (coated = base).
TEST(GltfMarkers, ClearCoatTestCoatedSamplesShowTheCoatsHighlight) {
    GLINT_REQUIRE_SHARED();
    for (const char* integrator : {"raster", "path"}) {
        SCOPED_TRACE(integrator);
        SceneJob job = sample("ClearCoatTest/glTF/ClearCoatTest.gltf", integrator, 240, 120,
                              integrator == std::string("path") ? 16 : 1);
        Diagnostics diagnostics;
        set_environment_map(job, std::string(GLINT_SOURCE_DIR) + "/scenes/sky.hdr", 1.0f, 0.0f,
                            diagnostics);
        job.ambient_light = Color(0.0f);
        // The first row ("simple coating"), face on, its three samples side by side.
        job.camera = Camera::look_at(Vec3(0, 5.25f, 14), Vec3(0, 5.25f, 0), Vec3(0, 1, 0), 14.0f);
        const Image image = test::render(job, 0, nullptr);
        // The flat plate behind each sample (2.1 apart: 73 pixels at this view), where it
        // mirrors the horizon: the mean over a 7 × 7 patch above the capsule.
        auto plate = [&](int column) {
            Color sum(0.0f);
            const int x0 = 30 + 73 * column;
            for (int y = 32; y < 39; ++y)
                for (int x = x0 - 3; x <= x0 + 3; ++x) sum += image.at(x, y);
            return sum / 49.0f;
        };
        const Color base = plate(0), coated = plate(1), coat = plate(2);
        // The coat adds its reflection (doubling the dark green of the red base) and takes its
        // Fresnel share from the base's light in and out (about 10% at this angle).
        EXPECT_GT(coated.y, base.y + 0.7f * coat.y);
        EXPECT_LT(coated.y, base.y + 1.2f * coat.y);
        EXPECT_GT(coated.x, 0.8f * base.x + 0.7f * coat.x);
        EXPECT_LT(coated.x, base.x + 1.2f * coat.x);
    }
}

}  // namespace
}  // namespace glint
