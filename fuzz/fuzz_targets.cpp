#include "fuzz_targets.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/error.h"
#include "core/fnv1a.h"
#include "film/partial_film.h"
#include "io/gltf_loader.h"
#include "io/json_scene_loader.h"
#include "io/obj_loader.h"
#include "io/pbrt_loader.h"
#include "io/ply_loader.h"
#include "render/render_options.h"
#include "render/renderer.h"
#include "visibility/camera_path.h"

namespace glint {

namespace {

// No folder to find external files in: the input is all there is.
constexpr const char* kNoFolder = "/nonexistent";

void fuzz_gltf(std::string_view input) {
    Scene scene;
    Diagnostics diagnostics;
    load_gltf_from_memory(reinterpret_cast<const uint8_t*>(input.data()), input.size(), "fuzz.gltf",
                          kNoFolder, ImportOptions{}, scene, diagnostics);
}

void fuzz_obj(std::string_view input) {
    Scene scene;
    Diagnostics diagnostics;
    load_obj_from_string(std::string(input), "fuzz.obj", kNoFolder, ImportOptions{}, scene,
                         diagnostics);
}

void fuzz_ply(std::string_view input) {
    Diagnostics diagnostics;
    const TriangleMesh mesh = read_ply_from_memory(std::string(input), "fuzz.ply", diagnostics);
    const size_t vertices = mesh.positions.size();
    for (uint32_t index : mesh.indices)
        if (index >= vertices) __builtin_trap();  // the loader promised checked indices
}

// A pbrt-v4 scene with its render settings, as `glint render scene.pbrt` reads it.
void fuzz_pbrt(std::string_view input) {
    Scene scene;
    Diagnostics diagnostics;
    RenderSection section;
    load_pbrt_from_string(std::string(input), "fuzz.pbrt", kNoFolder, scene, diagnostics, &section);
    RenderSettings settings = read_render_settings(section);
    report_unused_render_keys(section, settings, diagnostics);
}

// The scene format with its render settings, read by the render layer's option table.
RenderSettings read_json_scene(std::string_view input, Scene& scene) {
    Diagnostics diagnostics;
    RenderSection section;
    load_json_scene_from_string(std::string(input), "fuzz.json", kNoFolder, scene, diagnostics,
                                &section);
    RenderSettings settings = read_render_settings(section);
    report_unused_render_keys(section, settings, diagnostics);
    return settings;
}

void fuzz_json_scene(std::string_view input) {
    Scene scene;
    read_json_scene(input, scene);
}

// A level as `glint render` and `glint walk` use it: zones, portals and anti-portals culled and
// rasterised, from the scene's camera and along the camera path, on a tiny image of one sample
// (a level's own spp, 64 in door-ajar, multiplies the cost, not the paths the input reaches).
void fuzz_level(std::string_view input) {
    Scene scene;
    RenderSettings settings = read_json_scene(input, scene);
    settings.method = Method::kRaster;
    settings.cull = CullLevel::kAll;
    settings.width = 16;
    settings.height = 12;
    settings.samples_per_pixel = 1;
    render(scene, settings);
    if (scene.level.camera_path.empty()) return;
    for (float t : {0.0f, 0.5f, 1.0f}) {
        scene.camera = camera_on_path(scene, t);
        render(scene, settings);
    }
}

// Two properties of the film format (checkpoints and a farm's parts): the input as a film file
// must be read or refused with a message; and a film made from the input, written, changed in one
// byte the input chooses and read back, must be refused, and the unchanged bytes read back to the
// same film.
void fuzz_checkpoint(std::string_view input) {
    auto byte = [&](size_t i) { return i < input.size() ? uint8_t(input[i]) : uint8_t(0); };
    try {
        parse_film(input, "fuzz.glintfilm");
    } catch (const InputError&) {
    }

    PartialFilm film(ShareKind::kPasses, 1 + byte(0) % 4, 1 + byte(1) % 4, 1 + byte(2));
    Image pass(film.width, film.height);
    for (size_t i = 0; i < pass.pixels.size(); ++i)
        pass.pixels[i] = Color(float(byte(6 + i)), byte(7 + i) / 8.0f, -float(byte(8 + i)));
    for (uint32_t p = byte(2) % 2; p < film.job_shares; p += 2) film.add_share(p, pass);
    const std::string good = film_bytes(film);
    PartialFilm back = parse_film(good, "fuzz.glintfilm");
    if (back.shares != film.shares || back.sums != film.sums) __builtin_trap();
    std::string bad = good;
    bad[(size_t(byte(3)) | size_t(byte(4)) << 8) % bad.size()] ^= char(byte(5) | 1);
    try {
        parse_film(bad, "fuzz.glintfilm");
    } catch (const InputError&) {
        return;
    }
    __builtin_trap();  // a damaged film would have been read
}

constexpr FuzzTarget kTargets[] = {
    {"gltf", "the glTF loader, .gltf text and .glb binary", fuzz_gltf},
    {"obj", "the OBJ loader", fuzz_obj},
    {"ply", "the PLY loader, ASCII and binary", fuzz_ply},
    {"pbrt", "the pbrt-v4 importer and the render settings it sets", fuzz_pbrt},
    {"json_scene", "the JSON scene format and its render settings", fuzz_json_scene},
    {"level", "levels: zones, portals, anti-portals and camera paths, culled and drawn",
     fuzz_level},
    {"checkpoint", "checkpoint files, and the detection of any one-byte damage", fuzz_checkpoint},
};

}  // namespace

std::span<const FuzzTarget> fuzz_targets() { return kTargets; }

const FuzzTarget* find_fuzz_target(std::string_view name) {
    auto it = std::find_if(std::begin(kTargets), std::end(kTargets),
                           [&](const FuzzTarget& t) { return name == t.name; });
    return it == std::end(kTargets) ? nullptr : &*it;
}

}  // namespace glint
