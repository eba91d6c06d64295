#include <gtest/gtest.h>

#include <cstring>

#include "accel/accelerator.h"
#include "core/offset.h"
#include "core/rng.h"
#include "io/scene_loader.h"
#include "radiosity/patch_mesh.h"
#include "radiosity/radiosity_lookup.h"
#include "radiosity/radiosity_solver.h"
#include "render/renderer.h"
#include "shading/sampling.h"
#include "support/physical_test_scenes.h"

// Radiosity against closed forms (form factors of parallel and perpendicular squares, the white
// furnace, a point light over a floor), against its own energy bookkeeping and an independent
// Monte Carlo count of the light that escapes, against the path tracer on the Cornell box, and
// its two views against each other.

namespace glint {
namespace {

struct Solved {
    PatchMesh mesh;
    RadiositySolution solution;
    Scene patches;  // what the accelerator traces
    std::unique_ptr<Accelerator> accelerator;
};

std::unique_ptr<Solved> solve(const Scene& scene, float patch_size, float threshold = 1e-4f,
                              AcceleratorKind kind = AcceleratorKind::kBvh) {
    auto ptr = std::make_unique<Solved>();
    Solved& s = *ptr;
    s.mesh = build_patch_mesh(scene, patch_size);
    s.patches = patch_scene(s.mesh);
    s.accelerator = make_accelerator(s.patches, kind);
    RadiositySettings settings;
    settings.threshold = threshold;
    s.solution = solve_radiosity(s.mesh, scene, *s.accelerator, settings);
    return ptr;
}

// Howell's catalogue: directly opposed rectangles a × b at distance c.
double parallel_rectangles(double a, double b, double c) {
    double x = a / c, y = b / c;
    return 2.0 / (kPi * x * y) *
           (0.5 * std::log((1 + x * x) * (1 + y * y) / (1 + x * x + y * y)) +
            x * std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y)) +
            y * std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) - x * std::atan(x) -
            y * std::atan(y));
}

// Perpendicular rectangles sharing an edge of length l, widths w (the emitter) and h.
double perpendicular_rectangles(double l, double w, double h) {
    double H = h / l, W = w / l, a = (1 + H * H) * (1 + W * W) / (1 + H * H + W * W);
    double b = W * W * (1 + W * W + H * H) / ((1 + W * W) * (W * W + H * H));
    double c = H * H * (1 + H * H + W * W) / ((1 + H * H) * (H * H + W * W));
    return 1.0 / (kPi * W) *
           (W * std::atan(1 / W) + H * std::atan(1 / H) -
            std::sqrt(H * H + W * W) * std::atan(1 / std::sqrt(H * H + W * W)) +
            0.25 * std::log(a * std::pow(b, W * W) * std::pow(c, H * H)));
}

// A unit square emitter and a black receiver: everything the receiver absorbs is what the
// emitter sends it, so absorbed / emitted is the form factor from the emitter to the receiver.
double measured_form_factor(const std::string& receiver_vertices, float patch_size) {
    test::SceneJob scene = test::scene_from_json(R"({
        "materials": {"lamp": {"base_color": [0, 0, 0], "emission": [1, 1, 1]},
                      "black": {"base_color": [0, 0, 0], "one_sided": true}},
        "objects": [
            {"type": "polygon", "material": "lamp", "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]},
            {"type": "polygon", "material": "black", "vertices": )" +
                                                 receiver_vertices + "}]}");
    auto solved = solve(scene, patch_size);
    const Solved& s = *solved;
    EXPECT_GT(s.solution.emitted.x, 0.0);
    return s.solution.absorbed.x / s.solution.emitted.x;
}

TEST(Radiosity, FacingParallelSquaresHaveTheAnalyticFormFactor) {
    // The receiver faces −z, towards the emitter's front.
    double expected = parallel_rectangles(1, 1, 1);
    EXPECT_NEAR(expected, 0.19982, 1e-4);
    EXPECT_NEAR(measured_form_factor("[[0, 0, 1], [0, 1, 1], [1, 1, 1], [1, 0, 1]]", 0.1f),
                expected, 0.01 * expected);
}

TEST(Radiosity, PerpendicularSquaresSharingAnEdgeHaveTheAnalyticFormFactor) {
    double expected = perpendicular_rectangles(1, 1, 1);
    EXPECT_NEAR(expected, 0.20004, 1e-4);
    // The receiver stands on the emitter's edge y = 0, facing +y.
    EXPECT_NEAR(measured_form_factor("[[0, 0, 0], [0, 0, 1], [1, 0, 1], [1, 0, 0]]", 0.1f),
                expected, 0.03 * expected);
}

TEST(Radiosity, WhiteFurnaceGivesEmissionOverOneMinusAlbedo) {
    const Color emission(0.3f, 0.6f, 1.0f);
    const float albedo = 0.7f;
    test::SceneJob scene = test::furnace_scene(albedo, emission, "radiosity");
    auto solved = solve(scene, 0.5f);
    const Solved& s = *solved;
    ASSERT_TRUE(s.solution.converged);
    for (size_t i = 0; i < s.mesh.patches.size(); ++i) {
        if (s.mesh.patches[i].back) continue;  // the sphere's outside sees nothing
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(s.solution.radiance[i][c], emission[c] / (1.0f - albedo),
                        0.02 * emission[c] / (1.0f - albedo))
                << "patch " << i;
    }
}

// A unit room open at the front (z = 1) with a small ceiling lamp.
std::string open_room(const std::string& extra = "") {
    return R"({
        "render": {"width": 32, "height": 32, "spp": 4, "max_depth": 64, "integrator": "radiosity"},
        "camera": {"eye": [0.5, 0.5, 2.2], "look_at": [0.5, 0.5, 0], "fov": 40},
        "materials": {"wall": {"base_color": [0.6, 0.6, 0.6]}, "red": {"base_color": [0.6, 0.1, 0.1]},
                      "lamp": {"base_color": [0.5, 0.5, 0.5], "emission": [5, 5, 5]}},
        "objects": [
            {"type": "polygon", "material": "wall", "vertices": [[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]]},
            {"type": "polygon", "material": "wall", "vertices": [[0, 1, 0], [0, 1, 1], [1, 1, 1], [1, 1, 0]]},
            {"type": "polygon", "material": "wall", "vertices": [[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]]},
            {"type": "polygon", "material": "red", "vertices": [[0, 0, 0], [0, 0, 1], [0, 1, 1], [0, 1, 0]]},
            {"type": "polygon", "material": "wall", "vertices": [[1, 0, 0], [1, 1, 0], [1, 1, 1], [1, 0, 1]]},
            {"type": "polygon", "material": "lamp", "vertices": [[0.4, 0.99, 0.4], [0.6, 0.99, 0.4], [0.6, 0.99, 0.6], [0.4, 0.99, 0.6]]})" +
           extra + "]}";
}

// Emitted = absorbed + escaped, with the absorbed power read from the converged radiances
// ((1 − ρ)/ρ of what each patch reflects) and the escaped power counted independently, by
// cosine-distributed rays from every patch that leave the room.
TEST(Radiosity, EmittedPowerIsAbsorbedOrEscapes) {
    test::SceneJob scene = test::scene_from_json(open_room());
    auto solved = solve(scene, 0.1f);
    const Solved& s = *solved;
    double absorbed = 0.0, escaped = 0.0;
    Rng rng(1, 2);
    const int rays = 64;
    for (size_t i = 0; i < s.mesh.patches.size(); ++i) {
        const Patch& p = s.mesh.patches[i];
        double rho = p.reflectance.x, radiance = s.solution.radiance[i].x;
        double reflected = radiance - p.emission.x;
        ASSERT_GE(reflected, -1e-6);
        absorbed += (1.0 - rho) / rho * reflected * kPi * p.area;
        Frame frame = Frame::from_z(p.normal);
        int missed = 0;
        for (int k = 0; k < rays; ++k) {
            float a = rng.next_float(), b = rng.next_float();
            Vec3 origin = p.corners[0] + std::sqrt(a) * (1.0f - b) * (p.corners[1] - p.corners[0]) +
                          std::sqrt(a) * b * (p.corners[2] - p.corners[0]);
            Vec3 direction =
                frame.to_world(sample_cosine_hemisphere(Vec2(rng.next_float(), rng.next_float())));
            Hit hit;
            if (!s.accelerator->intersect(
                    Ray{offset_ray_origin(origin, p.normal, direction), direction, 0.0f, kInfinity},
                    hit))
                ++missed;
        }
        escaped += kPi * p.area * radiance * missed / rays;
    }
    const double emitted = s.solution.emitted.x;
    EXPECT_NEAR(absorbed + escaped, emitted, 0.02 * emitted);
    EXPECT_NEAR(s.solution.escaped.x, escaped, 0.03 * emitted);  // the solver's own count
    EXPECT_GT(escaped, 0.1 * emitted);                           // the opening matters
}

// Ctrl-C ends the shooting early with a valid, darker solution: light only ever adds.
TEST(Radiosity, AStoppedSolutionHoldsTheLightShotSoFar) {
    test::SceneJob scene = test::scene_from_json(open_room());
    auto finished = solve(scene, 0.1f);
    ASSERT_GT(finished->solution.shots, 600);
    const Solved& s = *finished;
    int asked = 0;
    RadiositySettings settings;
    settings.threshold = 1e-4f;
    RadiositySolution stopped = solve_radiosity(s.mesh, scene, *s.accelerator, settings, nullptr,
                                                [&] { return ++asked == 300; });
    EXPECT_TRUE(stopped.stopped);
    EXPECT_FALSE(stopped.converged);
    EXPECT_EQ(stopped.shots, 300);  // asked after every shot
    double sum_stopped = 0.0, sum_finished = 0.0;
    for (size_t i = 0; i < s.mesh.patches.size(); ++i) {
        for (int c = 0; c < 3; ++c)
            ASSERT_LE(stopped.radiance[i][c], s.solution.radiance[i][c] * (1.0f + 1e-5f)) << i;
        sum_stopped += luminance(stopped.radiance[i]);
        sum_finished += luminance(s.solution.radiance[i]);
    }
    EXPECT_LT(sum_stopped, sum_finished);
    EXPECT_GT(stopped.residual, finished->solution.residual);
}

// The diffuse Cornell box converges to the path-traced image: relMSE below the 5 % of the
// issue, and the mean within 2 %.
TEST(Radiosity, CornellBoxMatchesPathTracing) {
    GLINT_REQUIRE_SHARED();
    test::SceneJob path = test::cornell(64, 256, "path");
    path.settings.max_depth = 64;
    Image reference = render(path, 0, nullptr);
    test::SceneJob scene = test::cornell(64, 16, "radiosity");
    scene.settings.radiosity_view = RadiosityView::kRaycast;
    scene.settings.radiosity.patch_size = 70.0f;
    Image image = render(scene, 0, nullptr);
    double error = 0.0, sum = 0.0, reference_sum = 0.0;
    for (size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            double v = image.pixels[i][c], r = reference.pixels[i][c];
            error += (v - r) * (v - r) / (r * r + 0.01);
            sum += v;
            reference_sum += r;
        }
    EXPECT_LT(error / (3.0 * double(image.pixels.size())), 0.05);
    EXPECT_NEAR(sum, reference_sum, 0.02 * reference_sum);
}

// A point light over a floor: the same light as `path` gives (DESIGN.md's convention), here
// with one bounce (the floor sees nothing else).
TEST(Radiosity, PointLightLightsLikeThePathTracer) {
    std::string json = R"({
        "render": {"width": 32, "height": 32, "spp": 16, "max_depth": 1},
        "camera": {"eye": [0, 2, 2.5], "look_at": [0, 0, 0], "fov": 50},
        "materials": {"floor": {"base_color": [0.5, 0.5, 0.5]}},
        "lights": [{"type": "point", "position": [0.2, 1, 0.1], "intensity": 2}],
        "objects": [{"type": "polygon", "material": "floor", "vertices": [[-1, 0, 1], [1, 0, 1], [1, 0, -1], [-1, 0, -1]]}]})";
    test::SceneJob path = test::scene_from_json(json);
    path.settings.method = Method::kPath;
    test::SceneJob radiosity = test::scene_from_json(json);
    radiosity.settings.method = Method::kRadiosity;
    radiosity.settings.radiosity_view = RadiosityView::kRaycast;
    radiosity.settings.radiosity.patch_size = 0.05f;
    double a = test::channel_stats(render(path, 0, nullptr), 0).mean;
    double b = test::channel_stats(render(radiosity, 0, nullptr), 0).mean;
    EXPECT_GT(a, 0.02);
    EXPECT_NEAR(b, a, 0.01 * a);
}

// A wall splits a closed box; the lamp is on one side. Two-sided surfaces have a patch per side,
// so the other half of the box stays dark, the wall's own far side included.
TEST(Radiosity, AWallLitOnOneSideStaysDarkOnTheOther) {
    test::SceneJob scene = test::scene_from_json(open_room(R"(,
        {"type": "polygon", "material": "wall", "vertices": [[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]},
        {"type": "polygon", "material": "wall", "vertices": [[0, 0, 2], [0, 1, 2], [1, 1, 2], [1, 0, 2]]},
        {"type": "polygon", "material": "wall", "vertices": [[0, 0, 1], [1, 0, 1], [1, 0, 2], [0, 0, 2]]},
        {"type": "polygon", "material": "wall", "vertices": [[0, 1, 1], [0, 1, 2], [1, 1, 2], [1, 1, 1]]},
        {"type": "polygon", "material": "wall", "vertices": [[0, 0, 1], [0, 0, 2], [0, 1, 2], [0, 1, 1]]},
        {"type": "polygon", "material": "wall", "vertices": [[1, 0, 1], [1, 1, 1], [1, 1, 2], [1, 0, 2]]})"));
    auto solved = solve(scene, 0.125f);
    const Solved& s = *solved;
    float brightest_far = 0.0f, brightest_near = 0.0f;
    for (size_t i = 0; i < s.mesh.patches.size(); ++i) {
        const Patch& p = s.mesh.patches[i];
        bool far_side = p.centroid.z > 1.0f || (p.centroid.z == 1.0f && p.normal.z > 0.0f);
        bool inside = p.centroid.x > 0 && p.centroid.x < 1 && p.centroid.y > 0 && p.centroid.y < 1;
        if (!inside && p.centroid.z != 1.0f) continue;  // the outsides of the box
        float& brightest = far_side ? brightest_far : brightest_near;
        brightest = std::max(brightest, max_component(s.solution.radiance[i]));
    }
    EXPECT_GT(brightest_near, 1.0f);
    // Rays may slip through the rounding cracks where the separately gridded walls meet.
    EXPECT_LT(brightest_far, 1e-6f * brightest_near);
}

// The rasterizer's Gouraud view and the ray-cast lookup show the same solution.
TEST(Radiosity, RasterAndRaycastViewsAgree) {
    test::SceneJob scene = test::scene_from_json(open_room());
    scene.settings.width = scene.settings.height = 64;
    scene.settings.samples_per_pixel = 1;
    scene.settings.filter = PixelFilter::kPoint;  // the rasterizer's pixel centres
    scene.settings.radiosity.patch_size = 0.2f;
    Image raster = render(scene, 0, nullptr);
    scene.settings.radiosity_view = RadiosityView::kRaycast;
    Image raycast = render(scene, 0, nullptr);
    int close = 0;
    for (size_t i = 0; i < raster.pixels.size(); ++i)
        close += max_component(glm::abs(raster.pixels[i] - raycast.pixels[i])) <=
                 0.01f * max_component(raycast.pixels[i]) + 1e-4f;
    EXPECT_GT(close, int(0.97 * double(raster.pixels.size())));
}

// The raster view draws each tessellated triangle whole, so neighbouring faces split into
// different patch grids leave no cracks between them. Drawn patch by patch, the T-junctions where
// the tall block's faces meet (8 and 5 steps along the same edge) let the unlit inside of the
// block through: a dotted black outline in the README's view of the Cornell box.
TEST(Radiosity, TJunctionsBetweenPatchGridsLeaveNoCracks) {
    GLINT_REQUIRE_SHARED();
    Diagnostics diagnostics;
    test::SceneJob scene;
    static_cast<Scene&>(scene) = load_scene(
        (test::shared_dir() / "scenes/cornell-box/cornell-box.obj").string(), diagnostics);
    Camera camera =
        Camera::look_at(Vec3(278, 273, -800), Vec3(278, 273, 0), Vec3(0, 1, 0), 39.3077f);
    camera.near_clip = scene.camera.near_clip;
    camera.far_clip = scene.camera.far_clip;
    scene.camera = camera;
    scene.settings.width = scene.settings.height = 512;
    scene.settings.method = Method::kRadiosity;
    scene.settings.radiosity.max_shots = 64;  // the lamp's patches and a few more: cracks do not
                                              // depend on convergence
    Image raster = render(scene, 0, nullptr);
    scene.settings.radiosity_view = RadiosityView::kRaycast;
    Image raycast = render(scene, 0, nullptr);
    // Black in the raster view inside a region the ray tracer sees lit all around.
    auto lit = [&](int x, int y) { return max_component(raycast.at(x, y)) > 0.02f; };
    int dark = 0;
    for (int y = 1; y + 1 < raster.height; ++y)
        for (int x = 1; x + 1 < raster.width; ++x)
            dark += max_component(raster.at(x, y)) < 0.002f && lit(x, y) && lit(x - 1, y) &&
                    lit(x + 1, y) && lit(x, y - 1) && lit(x, y + 1);
    EXPECT_EQ(dark, 0);
}

TEST(Radiosity, ImagesAreIdenticalForOneAndTwoThreads) {
    test::SceneJob scene = test::scene_from_json(open_room());
    scene.settings.radiosity.patch_size = 0.2f;
    for (RadiosityView view : {RadiosityView::kRaster, RadiosityView::kRaycast}) {
        scene.settings.radiosity_view = view;
        Image one = render(scene, 1, nullptr), two = render(scene, 2, nullptr);
        EXPECT_EQ(
            0, std::memcmp(one.pixels.data(), two.pixels.data(), one.pixels.size() * sizeof(Color)))
            << name_of(kRadiosityViewNames, view);
    }
}

}  // namespace
}  // namespace glint
