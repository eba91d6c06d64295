#include "fuzz_targets.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/error.h"
#include "core/fnv1a.h"
#include "film/checkpoint.h"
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
// rasterised, from the scene's camera and along the camera path, on a tiny image.
void fuzz_level(std::string_view input) {
    Scene scene;
    RenderSettings settings = read_json_scene(input, scene);
    settings.method = Method::kRaster;
    settings.cull = CullLevel::kAll;
    settings.width = 16;
    settings.height = 12;
    render(scene, settings);
    if (scene.level.camera_path.empty()) return;
    for (float t : {0.0f, 0.5f, 1.0f}) {
        scene.camera = camera_on_path(scene, t);
        render(scene, settings);
    }
}

// Two properties of the checkpoint format. The input as a checkpoint file, resumed by the job its
// header claims (so the fuzzer gets past the header to the checksum and the sums); and a film made
// from the input, written, changed in one byte the input chooses and read back: that must be
// refused, and the unchanged bytes read back to the same film.
void fuzz_checkpoint(std::string_view input) {
    auto byte = [&](size_t i) { return i < input.size() ? uint8_t(input[i]) : uint8_t(0); };
    auto field = [&](size_t at, auto value) {
        if (input.size() >= at + sizeof value) std::memcpy(&value, input.data() + at, sizeof value);
        return value;
    };
    const uint64_t claimed = field(8, uint64_t(0));
    const int32_t width = field(16, int32_t(1)), height = field(20, int32_t(1));
    const bool small = width >= 1 && width <= 1024 && height >= 1 && height <= 1024;
    try {
        parse_checkpoint(input, "fuzz.checkpoint", claimed, small ? width : 1, small ? height : 1);
    } catch (const InputError&) {
    }

    Accumulator film(1 + byte(0) % 4, 1 + byte(1) % 4);
    film.passes = 1 + byte(2);
    for (size_t i = 0; i < film.sum.size(); ++i)
        film.sum[i] = glm::dvec3(byte(6 + i), byte(7 + i) / 8.0, -double(byte(8 + i)));
    Fnv1a hash;
    hash.bytes(input.data(), input.size());
    const uint64_t fingerprint = hash.hash();
    const std::string good = checkpoint_bytes(film, fingerprint);
    Accumulator back =
        parse_checkpoint(good, "fuzz.checkpoint", fingerprint, film.width, film.height);
    if (back.passes != film.passes || back.sum != film.sum) __builtin_trap();
    std::string bad = good;
    bad[(size_t(byte(3)) | size_t(byte(4)) << 8) % bad.size()] ^= char(byte(5) | 1);
    try {
        parse_checkpoint(bad, "fuzz.checkpoint", fingerprint, film.width, film.height);
    } catch (const InputError&) {
        return;
    }
    __builtin_trap();  // a damaged checkpoint would have resumed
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
