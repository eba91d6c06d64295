#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/rng.h"
#include "film/tone_map.h"
#include "io/scene_loader.h"
#include "render/raster_view.h"
#include "support/test_support.h"
#include "visibility/level_generator.h"

// Deferred shading (a G-buffer lit in one pass, lights culled per tile) against forward shading
// on the same scenes: the same image to within 1/255, on scenes glint did not write (the
// Khronos sample models, the Cornell box) as much as on its own.

namespace glint {
namespace {

struct Agreement {
    double identical = 0.0;  // share of 8-bit channels equal
    int worst_level = 0;     // largest 8-bit difference, linear
    float worst = 0.0f;      // largest difference of values clamped to [0, 1]
};

Agreement compare(const Image& forward, const Image& deferred) {
    Agreement a;
    const std::vector<uint8_t> f = to_linear_rgb8(forward), d = to_linear_rgb8(deferred);
    size_t same = 0;
    for (size_t i = 0; i < f.size(); ++i) {
        same += f[i] == d[i];
        a.worst_level = std::max(a.worst_level, std::abs(int(f[i]) - int(d[i])));
    }
    for (size_t i = 0; i < forward.pixels.size(); ++i)
        for (int k = 0; k < 3; ++k)
            a.worst = std::max(a.worst, std::abs(std::clamp(forward.pixels[i][k], 0.0f, 1.0f) -
                                                 std::clamp(deferred.pixels[i][k], 0.0f, 1.0f)));
    a.identical = double(same) / double(f.size());
    return a;
}

// Renders the scene both ways and holds them to 1/255; returns what was measured.
Agreement expect_pipelines_agree(const test::SceneJob& job, const std::string& name) {
    SCOPED_TRACE(name);
    test::SceneJob forward = job, deferred = job;
    forward.settings.method = deferred.settings.method = Method::kRaster;
    forward.settings.pipeline = RasterPipeline::kForward;
    deferred.settings.pipeline = RasterPipeline::kDeferred;
    const Agreement a =
        compare(test::render(forward, 0, nullptr), test::render(deferred, 0, nullptr));
    std::printf("%-40s identical %.4f%%, worst %d level(s), %.2e\n", name.c_str(),
                100.0 * a.identical, a.worst_level, a.worst);
    EXPECT_LE(a.worst_level, 1);
    EXPECT_LE(a.worst, 1.0f / 255.0f);
    return a;
}

test::SceneJob loaded(const std::string& path, int width, int height) {
    Diagnostics diagnostics;
    RenderSection section;
    test::SceneJob job(load_scene(path, diagnostics, &section));
    job.settings = read_render_settings(section);
    job.settings.width = width;
    job.settings.height = height;
    job.settings.samples_per_pixel = 1;
    return job;
}

// A floor of boxes under `lights` point and spot lights of finite range, and a two-sided sheet,
// with shininess and a per-light ambient term. (Blended surfaces, which glint's scene format
// lacks, come from the glTF sample models below.)
std::string many_lights_scene(int lights, float range) {
    std::string json = R"({
        "render": {"width": 160, "height": 100},
        "camera": {"eye": [0, 9, 16], "look_at": [0, 0, 0], "fov": 55},
        "ambient": [0.02, 0.02, 0.02],
        "materials": {
            "floor": {"diffuse": [0.6, 0.6, 0.6], "specular": [0.3, 0.3, 0.3], "shininess": 20},
            "box": {"base_color": [0.7, 0.4, 0.2], "metallic": 0.3, "roughness": 0.4},
            "sheet": {"diffuse": [0.2, 0.5, 0.8], "one_sided": false}},
        "objects": [
            {"type": "polygon", "material": "floor",
             "vertices": [[-20, 0, 20], [20, 0, 20], [20, 0, -20], [-20, 0, -20]]},
            {"type": "polygon", "material": "sheet",
             "vertices": [[-6, 0, -6], [-2, 0, -6], [-2, 4, -7], [-6, 4, -7]]})";
    Rng rng(7, 3);
    for (int i = 0; i < 40; ++i) {
        const float x = rng.next_float() * 36.0f - 18.0f, z = rng.next_float() * 36.0f - 18.0f;
        const float h = 0.5f + 2.0f * rng.next_float();
        json += ",\n{\"type\": \"box\", \"material\": \"box\", \"min\": [" + std::to_string(x) +
                ", 0, " + std::to_string(z) + "], \"max\": [" + std::to_string(x + 1.0f) + ", " +
                std::to_string(h) + ", " + std::to_string(z + 1.0f) + "]}";
    }
    json += "],\n\"lights\": [";
    for (int i = 0; i < lights; ++i) {
        const float x = rng.next_float() * 40.0f - 20.0f, z = rng.next_float() * 40.0f - 20.0f;
        const float y = 0.3f + 3.0f * rng.next_float();
        json +=
            std::string(i ? ",\n" : "") + "{\"type\": \"" + (i % 5 == 4 ? "spot" : "point") +
            "\", \"position\": [" + std::to_string(x) + ", " + std::to_string(y) + ", " +
            std::to_string(z) + "], \"direction\": [0, -1, 0], \"outer_angle\": 60, " +
            "\"color\": [" + std::to_string(rng.next_float()) + ", " +
            std::to_string(rng.next_float()) + ", 0.5], \"ambient\": [0.01, 0.01, 0.01], " +
            "\"intensity\": 4, \"range\": " + std::to_string(range * (0.5f + rng.next_float())) +
            "}";
    }
    return json + "]}";
}

TEST(RasterPipelines, ManyLightsOfFiniteRangeAgreeAndAreCulledPerTile) {
    test::SceneJob job = test::scene_from_json(many_lights_scene(500, 3.0f));
    expect_pipelines_agree(job, "500 point and spot lights");
    // The culling itself: most lights never reach most tiles.
    job.settings.method = Method::kRaster;
    job.settings.pipeline = RasterPipeline::kDeferred;
    RasterView view(job, job.settings);
    CullStats cull;
    view.draw(job.camera, job.settings, cull);
    const LightCullingStats& stats = view.renderer().light_culling();
    const double per_pixel = double(stats.light_evaluations) / double(stats.pixels);
    const double reaching = double(stats.lights_in_range) / double(stats.pixels);
    std::printf(
        "lit pixels %llu, lights shaded per pixel %.2f of 500, %.2f reach it; most in a "
        "cluster %u\n",
        static_cast<unsigned long long>(stats.pixels), per_pixel, reaching,
        stats.most_lights_in_a_tile);
    EXPECT_GT(stats.pixels, 10000u);
    EXPECT_GT(reaching, 2.0);
    EXPECT_LT(per_pixel, 2.5 * reaching);
}

TEST(RasterPipelines, FogShadowsAndBackgroundAgree) {
    test::SceneJob job = test::scene_from_json(many_lights_scene(6, 12.0f));
    job.settings.shadows = ShadowFilter::kPcf;
    job.settings.shadow_map_size = 512;
    expect_pipelines_agree(job, "6 lights, pcf shadows");
    struct Fog {
        const char* name;
        FogMode mode;
        FogDistance distance;
        FogEvaluation evaluation;
        bool height;
    };
    const Fog fogs[] = {
        {"linear Z fog per vertex", FogMode::kLinear, FogDistance::kDeviceDepth,
         FogEvaluation::kVertex, false},
        {"exp range fog per pixel", FogMode::kExp, FogDistance::kRange, FogEvaluation::kPixel,
         false},
        {"exp2 view fog per coordinate", FogMode::kExp2, FogDistance::kViewDepth,
         FogEvaluation::kCoordinate, false},
        {"height fog", FogMode::kNone, FogDistance::kRange, FogEvaluation::kPixel, true}};
    for (const Fog& f : fogs) {
        test::SceneJob fogged = job;
        fogged.fog.mode = f.mode;
        fogged.fog.distance = f.distance;
        fogged.fog.evaluation = f.evaluation;
        fogged.fog.start = f.distance == FogDistance::kDeviceDepth ? 0.9f : 5.0f;
        fogged.fog.end = f.distance == FogDistance::kDeviceDepth ? 1.0f : 40.0f;
        fogged.fog.density = 0.05f;
        fogged.fog.color = Color(0.5f, 0.6f, 0.7f);
        fogged.fog.apply_to_background = true;
        fogged.fog.height.enabled = f.height;
        fogged.fog.height.layers[0].density = 0.1f;
        fogged.fog.height.layers[0].falloff = 0.5f;
        expect_pipelines_agree(fogged, f.name);
    }
}

TEST(RasterPipelines, TheRepositorysScenesAgree) {
    for (const char* name : {"default.json", "materials.json", "sky-spheres.json",
                             "small-lights.json", "door-ajar.json"}) {
        test::SceneJob job = loaded(std::string(GLINT_SOURCE_DIR) + "/scenes/" + name, 200, 150);
        job.settings.shadows = ShadowFilter::kPcf;
        job.settings.shadow_map_size = 512;
        expect_pipelines_agree(job, name);
    }
}

TEST(RasterPipelines, AGeneratedLevelAgreesWithItsCulling) {
    test::SceneJob level = test::scene_from_json(generate_level(30, 4).dump());
    level.settings.width = 200;
    level.settings.height = 120;
    level.settings.shadows = ShadowFilter::kHard;
    level.settings.shadow_map_size = 512;
    expect_pipelines_agree(level, "30-room level, hard shadows");
}

TEST(RasterPipelines, TheCornellBoxAndTheKhronosSampleModelsAgree) {
    GLINT_REQUIRE_SHARED();
    test::SceneJob box =
        loaded((test::shared_dir() / "scenes/cornell-box/cornell-box.obj").string(), 160, 160);
    box.settings.shadows = ShadowFilter::kPcf;
    expect_pipelines_agree(box, "Cornell box, pcf");
    const std::string models = (test::assets_dir() / "gltf/khronos-sample-models/").string();
    for (const char* model :
         {"AlphaBlendModeTest", "ClearCoatTest", "NormalTangentTest", "LightsPunctualLamp",
          "MetalRoughSpheresNoTextures", "TextureSettingsTest", "UnlitTest", "VertexColorTest",
          "TwoSidedPlane", "CesiumMilkTruck"}) {
        const std::string path = models + model + "/glTF/" + model + ".gltf";
        expect_pipelines_agree(loaded(path, 160, 120), model);
    }
}

}  // namespace
}  // namespace glint
