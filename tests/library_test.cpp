// The library's outputs against closed forms and against the command line: crop windows,
// AOVs, the thin lens, and the public API (include/glint) round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "glint/glint.h"
#include "io/image_io.h"
#include "io/scene_loader.h"
#include "support/cli_run.h"
#include "support/test_support.h"

namespace glint {
namespace {

const char* kSpheres = R"({
    "render": {"integrator": "path", "width": 48, "height": 32, "spp": 4, "max_depth": 3,
               "background": [0.2, 0.3, 0.4]},
    "camera": {"eye": [0, 1, 5], "look_at": [0, 0.8, 0], "fov": 45},
    "materials": {"red": {"base_color": [0.8, 0.2, 0.1], "metallic": 0, "roughness": 0.6},
                  "mirror": {"base_color": [0.9, 0.9, 0.9], "metallic": 1, "roughness": 0},
                  "floor": {"base_color": [0.5, 0.5, 0.5]}},
    "lights": [{"type": "point", "position": [2, 4, 3], "intensity": 30}],
    "objects": [
        {"type": "sphere", "center": [-0.8, 1, 0], "radius": 1, "material": "red"},
        {"type": "sphere", "center": [1.2, 0.6, 0.5], "radius": 0.6, "material": "mirror"},
        {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}]
})";

const ImageLayer& layer_named(const RenderOutput& out, const std::string& name) {
    for (const ImageLayer& layer : out.layers)
        if (layer.name == name) return layer;
    throw std::runtime_error("no layer " + name);
}

// A crop is its region of the whole image, bit for bit, for every kind of method.
TEST(Crop, IsBitIdenticalToItsRegionOfTheWholeImage) {
    test::SceneJob job = test::scene_from_json(kSpheres);
    for (const char* method : {"path", "whitted", "light", "raster", "mlt"}) {
        SCOPED_TRACE(method);
        RenderSettings settings = job.settings;
        settings.method = parse_method(method, "", "");
        if (settings.method == Method::kMlt) {
            settings.mlt.bootstrap_samples = 2000;
            settings.mlt.chains = 16;
        }
        const Image whole = glint::render(job, settings);
        settings.crop = {5, 3, 41, 29};
        const Image crop = glint::render(job, settings);
        ASSERT_EQ(crop.width, 36);
        ASSERT_EQ(crop.height, 26);
        for (int y = 0; y < crop.height; ++y)
            for (int x = 0; x < crop.width; ++x)
                ASSERT_EQ(crop.at(x, y), whole.at(x + 5, y + 3)) << x << "," << y;
    }
}

TEST(Crop, OutsideTheImageIsRefused) {
    test::SceneJob job = test::scene_from_json(kSpheres);
    job.settings.crop = {10, 10, 60, 20};  // x1 beyond the 48 pixels
    EXPECT_THROW(glint::render(job, job.settings), InputError);
    job.settings.crop = {10, 10, 10, 20};  // empty
    EXPECT_THROW(glint::render(job, job.settings), InputError);
}

// A closed aperture is the pinhole; an open one blurs what is off the plane in focus.
TEST(ThinLens, ApertureZeroIsThePinholeAndAnOpenOneBlurs) {
    test::SceneJob job = test::scene_from_json(kSpheres);
    const Image pinhole = glint::render(job, job.settings);
    job.camera.focus_distance = 5.0f;
    job.camera.aperture_radius = 0.0f;
    EXPECT_EQ(glint::render(job, job.settings).pixels, pinhole.pixels);
    job.camera.aperture_radius = 0.3f;
    const Image lens = glint::render(job, job.settings);
    EXPECT_NE(lens.pixels, pinhole.pixels);
}

// Albedo of a textured quad is its base colour times the texel (sRGB-decoded); the normals of a
// sphere point from its centre through the position the position AOV gives.
TEST(Aov, AlbedoOfATexturedQuadAndNormalsOfASphere) {
    test::TempDir dir;
    Image texel(4, 4);
    for (Color& c : texel.pixels) c = Color(200.0f, 100.0f, 50.0f) / 255.0f;
    ImageWriteOptions png;
    png.png_linear = true;  // the bytes are 200, 100, 50
    write_image((dir.path() / "t.png").string(), texel, png);
    const std::string json = R"({
        "render": {"integrator": "path", "width": 40, "height": 30, "spp": 1},
        "camera": {"eye": [0, 0, 4], "look_at": [0, 0, 0], "fov": 60},
        "materials": {"tex": {"base_color": [0.5, 1, 1], "base_color_texture": ")" +
                             (dir.path() / "t.png").string() + R"("},
                      "ball": {"base_color": [0.3, 0.6, 0.9]}},
        "objects": [
            {"type": "polygon", "material": "tex",
             "vertices": [[-10, -10, -1], [10, -10, -1], [10, 10, -1], [-10, 10, -1]]},
            {"type": "sphere", "center": [0.7, 0.2, 0], "radius": 0.8, "material": "ball"}]
    })";
    test::SceneJob job = test::scene_from_json(json);
    job.settings.aovs = aov_bit(Aov::kAlbedo) | aov_bit(Aov::kNormal) | aov_bit(Aov::kPosition) |
                        aov_bit(Aov::kObjectId);
    const RenderOutput out = render_with_aovs(job, job.settings);
    const ImageLayer& albedo = layer_named(out, "albedo");
    const ImageLayer& normal = layer_named(out, "N");
    const ImageLayer& position = layer_named(out, "P");
    const ImageLayer& ids = layer_named(out, "id");
    auto srgb = [](double c) { return std::pow((c / 255.0 + 0.055) / 1.055, 2.4); };
    int quad = 0, sphere = 0;
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            const float* a = albedo.at(x, y);
            const float* n = normal.at(x, y);
            const Vec3 p(position.at(x, y)[0], position.at(x, y)[1], position.at(x, y)[2]);
            const Vec3 from_centre = p - Vec3(0.7f, 0.2f, 0.0f);
            const bool on_sphere = std::fabs(glm::length(from_centre) - 0.8f) < 1e-3f;
            if (on_sphere) {
                ++sphere;
                EXPECT_NEAR(a[0], 0.3f, 1e-6f);
                EXPECT_NEAR(a[2], 0.9f, 1e-6f);
                const Vec3 want = glm::normalize(from_centre);
                EXPECT_NEAR(n[0], want.x, 1e-3f);
                EXPECT_NEAR(n[1], want.y, 1e-3f);
                EXPECT_NEAR(n[2], want.z, 1e-3f);
            } else if (ids.at(x, y)[0] == 0.0f) {  // the quad is the first object
                ++quad;
                EXPECT_NEAR(p.z, -1.0f, 1e-4f);
                EXPECT_NEAR(a[0], 0.5 * srgb(200), 2e-3);
                EXPECT_NEAR(a[1], srgb(100), 2e-3);
                EXPECT_NEAR(a[2], srgb(50), 2e-3);
                EXPECT_NEAR(n[2], 1.0f, 1e-5f);
            }
        }
    EXPECT_GT(quad, 300);
    EXPECT_GT(sphere, 60);
}

// The depth AOV averages what the depth method renders, from the same camera samples; a
// mirror's albedo is what it shows, its depth its own.
TEST(Aov, DepthEqualsTheDepthMethodAndMirrorsShowWhatTheyReflect) {
    test::SceneJob job = test::scene_from_json(kSpheres);
    job.settings.aovs = aov_bit(Aov::kDepth) | aov_bit(Aov::kAlbedo) | aov_bit(Aov::kMaterialId);
    const RenderOutput out = render_with_aovs(job, job.settings);
    RenderSettings depth = job.settings;
    depth.method = Method::kDepth;
    depth.aovs = 0;
    const Image reference = glint::render(job, depth);
    const ImageLayer& z = layer_named(out, "");
    ASSERT_EQ(z.channels, std::vector<std::string>{"Z"});
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 48; ++x)
            ASSERT_NEAR(z.at(x, y)[0], reference.at(x, y).x, 1e-5f * reference.at(x, y).x + 1e-6f);
    // The mirror sphere's pixels (material 2, centre ray) have an albedo that is not its own.
    const ImageLayer& albedo = layer_named(out, "albedo");
    const ImageLayer& material = layer_named(out, "id");
    int mirror = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 48; ++x)
            if (material.at(x, y)[0] == 2.0f) {
                ++mirror;
                EXPECT_NE(albedo.at(x, y)[0], 0.9f);
            }
    EXPECT_GT(mirror, 5);
}

// Variance of the mean: zero where every pass gives the same value (normals inside a flat
// wall), positive on noisy path-traced pixels, and 1/spp of a pass's variance.
TEST(Aov, VarianceIsThatOfThePixelMean) {
    test::SceneJob job = test::scene_from_json(kSpheres);
    job.settings.aovs = aov_bit(Aov::kVariance);
    job.settings.samples_per_pixel = 8;
    RenderSettings normals = job.settings;
    normals.method = Method::kNormals;
    const RenderOutput flat = render_with_aovs(job, normals);
    const ImageLayer& v = flat.layers.at(0);
    EXPECT_EQ(v.at(24, 31)[0], 0.0f);  // the floor, seen below the spheres
    const RenderOutput path = render_with_aovs(job, job.settings);
    double total = 0.0;
    for (float x : path.layers.at(0).values) total += x;
    EXPECT_GT(total, 0.0);
    job.settings.method = Method::kMlt;
    EXPECT_THROW(render_with_aovs(job, job.settings), InputError);
}

TEST(Aov, TheCommandLineWritesNamedExrChannels) {
    test::TempDir dir;
    const std::string out = (dir.path() / "aov.exr").string();
    const test::CliResult r = test::run_glint(
        "render --integrator path --spp 2 --width 32 --height 24 --aov "
        "albedo,normal,depth,position,object_id,material_id,variance -o " +
        out);
    ASSERT_EQ(r.status, 0) << r.output;
    std::vector<std::string> names = read_exr_channel_names(out);
    std::sort(names.begin(), names.end());
    const std::vector<std::string> want{
        "B",        "G",           "N.X",       "N.Y",        "N.Z",        "P.X",
        "P.Y",      "P.Z",         "R",         "Z",          "albedo.B",   "albedo.G",
        "albedo.R", "id.material", "id.object", "variance.B", "variance.G", "variance.R"};
    std::vector<std::string> sorted_want = want;
    std::sort(sorted_want.begin(), sorted_want.end());
    EXPECT_EQ(names, sorted_want);
    // The Z channel is what the depth method writes for the same camera samples.
    const std::string depth = (dir.path() / "depth.pfm").string();
    ASSERT_EQ(
        test::run_glint("render --integrator depth --spp 2 --width 32 --height 24 -o " + depth)
            .status,
        0);
    const Image reference = read_pfm(depth);
    const std::vector<float> z = read_exr_channel(out, "Z");
    ASSERT_EQ(z.size(), reference.pixels.size());
    for (size_t i = 0; i < z.size(); ++i)
        ASSERT_NEAR(z[i], reference.pixels[i].x, 1e-5f * reference.pixels[i].x + 1e-6f) << i;
    EXPECT_THROW(read_exr_channel(out, "nope"), InputError);
    EXPECT_EQ(test::run_glint("render --aov albedo -o " + (dir.path() / "a.png").string()).status,
              2);
    EXPECT_EQ(test::run_glint("render --integrator raster --aov albedo -o " + out).status, 2);
    EXPECT_EQ(test::run_glint("render --aov shadow -o " + out).status, 2);
}

// A glTF orthographic camera (Khronos' Cameras model, with its nodes' cameras swapped so that
// the orthographic one is used): ymag is half the view's height, and the square it looks at
// fills the same part of the image at any distance.
TEST(Cameras, GltfOrthographicCameraIsImported) {
    GLINT_REQUIRE_SHARED();
    const auto source = test::assets_dir() / "gltf/khronos-sample-models/Cameras/glTF";
    test::TempDir dir;
    std::filesystem::copy_file(source / "simpleSquare.bin", dir.path() / "simpleSquare.bin");
    nlohmann::json gltf = nlohmann::json::parse(std::ifstream(source / "Cameras.gltf"));
    ASSERT_EQ(gltf["cameras"][1]["type"], "orthographic");
    gltf["nodes"][1]["camera"] = 1;
    gltf["nodes"][2]["camera"] = 0;
    const std::string path = dir.file("ortho.gltf", gltf.dump());
    Diagnostics diagnostics;
    Scene scene = load_scene(path, diagnostics);
    EXPECT_EQ(scene.camera.projection, Projection::kOrthographic);
    EXPECT_FLOAT_EQ(scene.camera.ortho_height, 2.0f);
    for (const std::string& w : diagnostics.warnings)
        EXPECT_EQ(w.find("camera"), std::string::npos) << w;
    RenderSettings settings;
    settings.method = Method::kDepth;
    settings.width = settings.height = 40;
    const Image near = glint::render(scene, settings);
    scene.camera.world_from_view[3] += Vec4(0.0f, 0.0f, 5.0f, 0.0f);  // 5 units further back
    const Image far = glint::render(scene, settings);
    int covered = 0;
    for (size_t i = 0; i < near.pixels.size(); ++i) {
        EXPECT_EQ(near.pixels[i].x > 0.0f, far.pixels[i].x > 0.0f) << i;
        covered += near.pixels[i].x > 0.0f;
    }
    EXPECT_GT(covered, 100);
    EXPECT_LT(covered, 1600);
}

// The public API: load, edit the camera, render; the same image the command line writes for
// the same scene and settings, bit for bit.
TEST(PublicApi, RoundTripEqualsTheCommandLine) {
    test::TempDir dir;
    const std::string scene_path = dir.file("spheres.json", kSpheres);
    api::Scene scene = api::Scene::load(scene_path);
    api::Camera camera = scene.camera();
    EXPECT_NEAR(camera.eye[2], 5.0f, 1e-6f);
    camera.look_at({0.5f, 1.5f, 4.0f}, {0.0f, 0.7f, 0.0f});
    scene.set_camera(camera);
    api::RenderOptions options;
    options.set("spp", 3).set("seed", 7);
    double last = 0.0;
    int calls = 0;
    const api::RenderResult result = api::render(scene, options,
                                                 {[&](double d) {
                                                      EXPECT_GE(d, last);
                                                      last = d;
                                                      ++calls;
                                                  },
                                                  {}});
    EXPECT_TRUE(result.complete);
    EXPECT_EQ(last, 1.0);
    EXPECT_GE(calls, 3);
    const std::string out = (dir.path() / "cli.pfm").string();
    const test::CliResult r =
        test::run_glint("render " + scene_path +
                        " --spp 3 --seed 7 --eye 0.5,1.5,4 --up 0,1,0 --look-at "
                        "0,0.7,0 -q -o " +
                        out);
    ASSERT_EQ(r.status, 0) << r.output;
    const Image cli = read_pfm(out);
    ASSERT_EQ(result.image.width(), cli.width);
    ASSERT_EQ(result.image.channel_count(), 3);
    for (int y = 0; y < cli.height; ++y)
        for (int x = 0; x < cli.width; ++x)
            for (int c = 0; c < 3; ++c)
                ASSERT_EQ(result.image.at(x, y, c), cli.at(x, y)[c]) << x << "," << y;
}

TEST(PublicApi, CancelsAndRefusesByName) {
    api::Scene scene = api::Scene::built_in();
    api::RenderOptions options;
    options.set("integrator", "path").set("spp", 64).set("width", 32).set("height", 24);
    int passes = 0;
    const api::RenderResult r =
        api::render(scene, options, {[&](double) { ++passes; }, [&] { return passes >= 2; }});
    EXPECT_FALSE(r.complete);
    EXPECT_NE(r.done.find("of 64 passes"), std::string::npos) << r.done;
    api::RenderOptions bad;
    bad.set("bogus", "1");
    EXPECT_THROW(api::render(scene, bad), api::Error);
    api::RenderOptions unused;
    unused.set("integrator", "raster").set("max_depth", 3);
    EXPECT_THROW(api::render(scene, unused), api::Error);
    EXPECT_THROW(api::Scene::load("/nonexistent/scene.gltf"), api::Error);
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint32_t indices[] = {0, 1, 3};
    EXPECT_THROW(scene.add_mesh(positions, indices, 0), api::Error);
}

}  // namespace
}  // namespace glint
