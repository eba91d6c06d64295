#include <gtest/gtest.h>

#include <cstring>

#include "io/scene_loader.h"
#include "render/renderer.h"
#include "support/bumpy_torus.h"
#include "support/physical_test_scenes.h"
#include "support/test_support.h"

// The physically based integrators against closed forms and against each other: the white
// furnace, path tracing with and without next-event estimation, and light tracing, on the
// Cornell box; determinism; no NaN or infinity ever reaching the film.

namespace glint {
namespace {

using test::channel_stats;
using test::cornell;
using test::furnace_scene;
using test::Stats;
using test::two_render_mean;

TEST(PathTracing, WhiteFurnaceGivesEmissionOverOneMinusAlbedo) {
    for (const char* integrator : {"path", "light"})
        for (float albedo : {0.5f, 0.8f}) {
            SCOPED_TRACE(std::string(integrator) + ", albedo " + std::to_string(albedo));
            const Color emission(0.3f, 0.6f, 1.0f);
            Image image = render(furnace_scene(albedo, emission, integrator), 0, nullptr);
            for (int c = 0; c < 3; ++c) {
                double expected = emission[c] / (1.0 - albedo);
                Stats s = channel_stats(image, c);
                EXPECT_NEAR(s.mean, expected, 4.0 * s.error + 1e-3 * expected) << c;
                EXPECT_LT(s.error, 0.05 * expected);  // the test has power
            }
        }
}

// Two estimators agree on the image below its top quarter (where the Cornell box's light is,
// whose edge pixels are the noisiest) and on each of 4 × 4 regions, within four combined standard
// errors. Returns the relative tolerance of the large region, to show the test's power.
double expect_same_means(test::SceneJob a, test::SceneJob b) {
    Image a1 = render(a, 0, nullptr), b1 = render(b, 0, nullptr);
    a.settings.seed = b.settings.seed = 17;
    Image a2 = render(a, 0, nullptr), b2 = render(b, 0, nullptr);
    const int size = a.settings.width, cell = size / 4;
    double worst = 0.0;
    auto compare = [&](int x0, int y0, int x1, int y1, const std::string& where) {
        for (int c = 0; c < 3; ++c) {
            Stats sa = two_render_mean(a1, a2, c, x0, y0, x1, y1),
                  sb = two_render_mean(b1, b2, c, x0, y0, x1, y1);
            double tolerance = 4.0 * std::hypot(sa.error, sb.error);
            EXPECT_NEAR(sa.mean, sb.mean, tolerance + 1e-5) << where << " channel " << c;
            if (where == "below the ceiling") worst = std::max(worst, tolerance / sa.mean);
        }
    };
    compare(0, size / 4, size, size, "below the ceiling");
    for (int ry = 0; ry < 4; ++ry)
        for (int rx = 0; rx < 4; ++rx)
            compare(rx * cell, ry * cell, (rx + 1) * cell, (ry + 1) * cell,
                    "region " + std::to_string(rx) + "," + std::to_string(ry));
    return worst;
}

TEST(PathTracing, PathAndLightTracingAgreeOnTheCornellBox) {
    GLINT_REQUIRE_SHARED();
    // A 3% error in either (checked by scaling the light tracer's importance) fails this.
    EXPECT_LT(expect_same_means(cornell(48, 64, "path"), cornell(48, 64, "light")), 0.02);
}

// A room under a large ceiling light with a rough metal, a glossy plastic, a glass and a
// diffuse ball: every lobe, weighed by MIS against light sampling or found by BSDF sampling alone.
test::SceneJob glossy_room() {
    return test::scene_from_json(R"({
        "render": {"width": 32, "height": 32, "spp": 32, "max_depth": 5, "integrator": "path"},
        "camera": {"eye": [0, 1, 3.2], "look_at": [0, 0.9, 0], "fov": 55},
        "materials": {
            "wall": {"base_color": [0.7, 0.7, 0.7]},
            "red": {"base_color": [0.7, 0.15, 0.1]},
            "light": {"base_color": [0, 0, 0], "emission": [3, 3, 3]},
            "metal": {"base_color": [0.9, 0.7, 0.4], "metallic": 1, "roughness": 0.35},
            "plastic": {"base_color": [0.2, 0.3, 0.7], "specular": [0.3, 0.3, 0.3], "shininess": 60},
            "glass": {"transmission": 1, "ior": 1.5}},
        "objects": [
            {"type": "polygon", "material": "wall", "vertices": [[-1.5, 0, 1.5], [1.5, 0, 1.5], [1.5, 0, -1.5], [-1.5, 0, -1.5]]},
            {"type": "polygon", "material": "wall", "vertices": [[-1.5, 0, -1.5], [1.5, 0, -1.5], [1.5, 2, -1.5], [-1.5, 2, -1.5]]},
            {"type": "polygon", "material": "red", "vertices": [[-1.5, 0, 1.5], [-1.5, 0, -1.5], [-1.5, 2, -1.5], [-1.5, 2, 1.5]]},
            {"type": "polygon", "material": "wall", "vertices": [[1.5, 0, -1.5], [1.5, 0, 1.5], [1.5, 2, 1.5], [1.5, 2, -1.5]]},
            {"type": "polygon", "material": "light", "vertices": [[-1.2, 2, -1.2], [1.2, 2, -1.2], [1.2, 2, 1.2], [-1.2, 2, 1.2]]},
            {"type": "sphere", "center": [-0.8, 0.4, -0.3], "radius": 0.4, "material": "metal"},
            {"type": "sphere", "center": [0.0, 0.4, 0.3], "radius": 0.4, "material": "glass"},
            {"type": "sphere", "center": [0.8, 0.4, -0.3], "radius": 0.4, "material": "plastic"},
            {"type": "box", "min": [-0.3, 0, -1.2], "max": [0.3, 1.2, -0.8], "material": "wall"}]})");
}

TEST(PathTracing, WithAndWithoutNextEventEstimationAgree) {
    test::SceneJob without = glossy_room();
    without.settings.next_event = false;
    without.settings.samples_per_pixel = 256;
    test::SceneJob with = glossy_room();
    with.settings.samples_per_pixel = 64;
    EXPECT_LT(expect_same_means(with, without), 0.02);
}

// The same on the Cornell box, whose small light BSDF sampling alone finds rarely: many more
// samples without NEE, and a looser bound on the test's power.
TEST(PathTracing, WithAndWithoutNextEventEstimationAgreeOnTheCornellBox) {
    GLINT_REQUIRE_SHARED();
    test::SceneJob with = cornell(32, 16, "path"), without = cornell(32, 512, "path");
    without.settings.next_event = false;
    EXPECT_LT(expect_same_means(with, without), 0.06);
}

// The Cornell box OBJ has no camera: the framing camera looks in through its open side, and the
// light it sees is the MTL's.
TEST(PathTracing, CornellBoxRendersWithoutACamera) {
    GLINT_REQUIRE_SHARED();
    Diagnostics diagnostics;
    test::SceneJob scene = load_scene(
        (test::shared_dir() / "scenes/cornell-box/cornell-box.obj").string(), diagnostics);
    EXPECT_LT(scene.camera.eye().z, scene.finite_bounds().min.z);  // in front of the opening
    scene.settings.width = scene.settings.height = 24;
    scene.settings.samples_per_pixel = 4;
    scene.settings.method = Method::kPath;
    Image image = render(scene, 0, nullptr);
    EXPECT_GT(channel_stats(image, 0).mean, 0.05);
}

// Noise of an estimator: the mean squared difference of two renders with different seeds.
double noise(test::SceneJob scene) {
    Image a = render(scene, 0, nullptr);
    scene.settings.seed += 101;
    Image b = render(scene, 0, nullptr);
    double sum = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        Color d = a.pixels[i] - b.pixels[i];
        sum += glm::dot(d, d);
    }
    return sum / double(a.pixels.size());
}

// Scrambled Sobol samples converge to the same image as independent ones, with less noise at
// the same sample count (the reason to use them).
TEST(PathTracing, SobolSamplesConvergeToTheSameImageWithLessNoise) {
    GLINT_REQUIRE_SHARED();
    test::SceneJob sobol = cornell(48, 32, "path"), independent = sobol;
    independent.settings.sampler = SamplerKind::kIndependent;
    EXPECT_LT(expect_same_means(sobol, independent), 0.02);
    test::SceneJob sobol16 = cornell(32, 16, "path"), independent16 = sobol16;
    independent16.settings.sampler = SamplerKind::kIndependent;
    EXPECT_LT(noise(sobol16), 0.8 * noise(independent16));
}

TEST(PathTracing, ImagesAreIdenticalForOneAndTwoThreads) {
    GLINT_REQUIRE_SHARED();
    for (const char* integrator : {"path", "light"}) {
        test::SceneJob scene = cornell(40, 3, integrator);
        scene.settings.filter = PixelFilter::kGaussian;
        Image one = render(scene, 1, nullptr), two = render(scene, 2, nullptr);
        EXPECT_EQ(
            0, std::memcmp(one.pixels.data(), two.pixels.data(), one.pixels.size() * sizeof(Color)))
            << integrator;
    }
}

// A lamp mesh in the plane z = 0 lighting a wall 556 units away (the Cornell box's scale): shadow
// rays end a tiny absolute step off the lamp, and Embree, intersecting in single precision
// relative to the ray's length, used to find the lamp itself at t = 1 — the wall went black.
TEST(PathTracing, ShadowRaysReachAFarLampInACoordinatePlane) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 16, "height": 16, "spp": 16, "max_depth": 1, "light_samples": 4},
        "camera": {"eye": [278, 278, 200], "look_at": [278, 278, 556], "fov": 40},
        "materials": {"lamp": {"base_color": [0, 0, 0], "emission": [1, 1, 1]},
                      "wall": {"base_color": [0.5, 0.5, 0.5]}},
        "objects": [
            {"type": "polygon", "material": "wall", "vertices": [[0, 0, 556], [0, 556, 556], [556, 556, 556], [556, 0, 556]]}]})");
    // The lamp as a mesh: Embree intersects meshes itself (polygons through glint's routine).
    TriangleMesh lamp;
    lamp.positions = {Vec3(0, 0, 0), Vec3(556, 0, 0), Vec3(556, 556, 0), Vec3(0, 556, 0)};
    lamp.indices = {0, 1, 2, 0, 2, 3};
    scene.meshes.push_back(lamp);
    Instance inst;
    inst.shape = uint32_t(scene.meshes.size() - 1);
    inst.material = 1;  // "lamp", the first material the scene defined
    ASSERT_GT(max_component(scene.materials[1].emission), 0.0f);
    scene.instances.push_back(inst);
    for (const char* integrator : {"path", "raycast"}) {
        scene.settings.method = parse_method(integrator, "", "");
        double bvh = channel_stats(render(scene, 0, nullptr, AcceleratorKind::kBvh), 0).mean;
        double embree = channel_stats(render(scene, 0, nullptr, AcceleratorKind::kEmbree), 0).mean;
        EXPECT_GT(bvh, 0.05) << integrator;
        EXPECT_NEAR(embree, bvh, 0.02 * bvh) << integrator;
    }
}

// Degenerate geometry (zero-area and needle triangles, a sphere of radius 1e-30, coincident
// surfaces) and extreme materials (mirror-smooth metal, index 1 and 10 glass, huge emission,
// shininess 1e6): every pixel stays finite.
TEST(PathTracing, NoNanOrInfinityReachesTheFilm) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 24, "height": 24, "spp": 4, "max_depth": 12, "background": [0.2, 0.2, 0.2]},
        "camera": {"eye": [0, 1, 4], "look_at": [0, 0.5, 0], "fov": 60},
        "materials": {
            "metal": {"base_color": [1, 1, 1], "metallic": 1, "roughness": 0},
            "thin": {"transmission": 1, "ior": 1.0},
            "dense": {"transmission": 1, "ior": 10},
            "frosted": {"transmission": 1, "ior": 1.5, "roughness": 0.01},
            "hot": {"emission": [1e30, 1e30, 1e30]},
            "sharp": {"specular": [1, 1, 1], "shininess": 1e6}},
        "lights": [{"type": "point", "position": [0, 2, 0], "intensity": 1e20},
                   {"type": "spot", "position": [1, 2, 1], "direction": [0, -1, 0], "intensity": 5}],
        "objects": [
            {"type": "polygon", "material": "sharp", "vertices": [[-3, 0, 3], [3, 0, 3], [3, 0, -3], [-3, 0, -3]]},
            {"type": "polygon", "material": "metal", "vertices": [[-3, 0, 3], [3, 0, 3], [3, 0, -3], [-3, 0, -3]]},
            {"type": "sphere", "center": [-0.8, 0.5, 0], "radius": 0.5, "material": "thin"},
            {"type": "sphere", "center": [0.8, 0.5, 0], "radius": 0.5, "material": "dense"},
            {"type": "sphere", "center": [0, 1.2, -1], "radius": 0.4, "material": "frosted"},
            {"type": "sphere", "center": [0, 0.3, 1], "radius": 1e-30, "material": "hot"},
            {"type": "polygon", "material": "hot", "vertices": [[0, 2.5, 0], [1e-6, 2.5, 0], [0, 2.5, 1e-6]]}]})");
    TriangleMesh degenerate;
    degenerate.positions = {Vec3(0, 1, 0), Vec3(0, 1, 0), Vec3(0, 1, 0),
                            Vec3(1, 1, 0), Vec3(2, 1, 0), Vec3(1, 1.0000001f, 0)};
    degenerate.indices = {0, 1, 2, 3, 4, 5};
    scene.meshes.push_back(degenerate);
    Instance inst;
    inst.material = 4;
    scene.instances.push_back(inst);
    for (const char* integrator : {"path", "light"}) {
        scene.settings.method = parse_method(integrator, "", "");
        Image image = render(scene, 0, nullptr);
        for (const Color& c : image.pixels) ASSERT_TRUE(is_finite(c)) << integrator;
    }
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// A 6 × 6 floor under one emissive object (JSON), 32 × 32 at 128 spp, depth 3.
test::SceneJob lamp_over_floor(const std::string& lamp, const char* integrator, bool next_event) {
    test::SceneJob j = test::scene_from_json(std::string(R"({
        "render": {"width": 32, "height": 32, "spp": 128, "max_depth": 3, "integrator": ")") +
                                             integrator + R"("},
        "camera": {"eye": [0, 2, 6], "look_at": [0, 0.5, 0], "fov": 40},
        "materials": {"floor": {"base_color": [0.7, 0.7, 0.7]},
                      "lamp": {"base_color": [0, 0, 0], "emission": [30, 25, 20]}},
        "objects": [
            {"type": "polygon", "material": "floor",
             "vertices": [[-3, 0, 3], [3, 0, 3], [3, 0, -3], [-3, 0, -3]]}, )" +
                                             lamp + "]}");
    j.settings.next_event = next_event;
    return j;
}

// Path tracing with and without next-event estimation agree on the floor (rows 20 to 32, below
// the lamp's image), and so does `integrator` when given.
void expect_the_floor_lit_alike(const std::string& lamp, const char* integrator = nullptr) {
    const Image with = render(lamp_over_floor(lamp, "path", true), 0, nullptr);
    const Image without = render(lamp_over_floor(lamp, "path", false), 0, nullptr);
    for (int c = 0; c < 3; ++c) {
        Stats a = channel_stats(with, c, 0, 20), b = channel_stats(without, c, 0, 20);
        EXPECT_NEAR(a.mean, b.mean, 4.0 * std::hypot(a.error, b.error)) << c;
        EXPECT_GT(a.mean, 0.05);
    }
    if (!integrator) return;
    const Image other = render(lamp_over_floor(lamp, integrator, true), 0, nullptr);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(channel_stats(other, c, 0, 20).mean, channel_stats(with, c, 0, 20).mean,
                    0.05 * channel_stats(with, c, 0, 20).mean)
            << integrator << " " << c;
}

// An emissive sphere is a light sampled by next-event estimation and weighed by MIS against the
// BSDF's hits on it.
TEST(PathTracing, EmissiveSpheresLightTheSceneWithAndWithoutNextEvents) {
    expect_the_floor_lit_alike(
        R"({"type": "sphere", "center": [0, 1.5, 0], "radius": 0.3, "material": "lamp"})");
}

// An emissive box, turned so that no face is axis-aligned, is a light of twelve triangles: next
// events find it with the density BSDF-sampled rays see, and the light tracer, which can only
// start paths on emitters it samples, sees the floor lit as `path` does. (Boxes used to light
// nothing: `light` rendered this floor black.)
TEST(PathTracing, EmissiveBoxesAreLights) {
    expect_the_floor_lit_alike(R"({"type": "box", "min": [-0.3, -0.2, -0.25],
        "max": [0.3, 0.2, 0.25], "material": "lamp",
        "transform": {"translate": [0, 1.5, 0], "rotate": {"axis": [1, 1, 0], "degrees": 35}}})",
                               "light");
}

}  // namespace
}  // namespace glint
