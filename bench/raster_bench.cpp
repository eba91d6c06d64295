// Software rasterizer throughput: frame time and million triangles per second at 1920×1080 on
// the 1M-triangle bumpy torus (bench/README.md) with per-pixel lighting and exponential fog, and
// fill rate (million pixels per second) for 16 overlapping full-screen quads, on 1 and 2
// threads; the torus with its light's hard shadows from a cube map drawn every frame; the same
// with 4× and 8× multisampling, and their cost. Medians of --runs runs.
//   raster_bench [--runs N] [--width W] [--height H] [--torus NU NV]
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "core/thread_limit.h"
#include "film/tone_map.h"
#include "raster/raster_renderer.h"
#include "support/bumpy_torus.h"

namespace {

using namespace glint;
using Clock = std::chrono::steady_clock;

// Frames of a renderer prepared once (tessellation, mipmaps), as a real-time loop draws them and
// as the anchor draws from a vertex buffer uploaded once; the first frame warms the buffers.
// With shadows the light moves by a hair every frame, so that each frame draws its shadow maps
// again (they are kept while nothing moves), as the anchor does. `mean_red`, when given, gets the
// last frame's mean 8-bit red (linear, as the anchor's buffer holds it).
double median_seconds(Scene& scene, const RasterSettings& settings, int runs,
                      double* mean_red = nullptr) {
    RasterRenderer renderer(scene, settings);
    renderer.render(scene.camera, RasterShading::kPhong);
    std::vector<double> times;
    const Vec3 light = scene.lights[0].position;
    for (int run = 0; run < runs; ++run) {
        if (settings.shadows != ShadowFilter::kOff)
            scene.lights[0].position.x = light.x * (run % 2 == 0 ? 1.000001f : 1.0f);
        auto start = Clock::now();
        const Image& frame = renderer.render(scene.camera, RasterShading::kPhong);
        times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
        if (mean_red && run == runs - 1) {
            const std::vector<uint8_t> bytes = to_linear_rgb8(frame);
            double sum = 0.0;
            for (size_t i = 0; i < bytes.size(); i += 3) sum += bytes[i];
            *mean_red = sum / double(bytes.size() / 3);
        }
    }
    scene.lights[0].position = light;
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

Scene torus_scene(int nu, int nv) {
    Scene scene;
    scene.meshes.push_back(make_bumpy_torus(nu, nv));
    Material m;
    m.set_base_color(Color(0.7f, 0.5f, 0.3f));
    m.specular = Color(0.3f);
    m.shininess = 32.0f;
    Instance inst;
    inst.material = scene.add_material(m);
    scene.instances.push_back(inst);
    scene.camera = Camera::look_at(Vec3(0, 1.6f, 1.9f), Vec3(0.0f), Vec3(0, 1, 0), 50.0f);
    scene.camera.near_clip = 0.1f;
    scene.camera.far_clip = 20.0f;
    Light light;
    light.position = Vec3(1, 3, 2);
    light.intensity = 8.0f;
    scene.lights.push_back(light);
    scene.ambient_light = Color(0.05f);
    scene.fog.mode = FogMode::kExp;
    scene.fog.density = 0.2f;
    scene.fog.color = Color(0.6f, 0.65f, 0.7f);
    return scene;
}

// 16 full-screen quads, back to front, so every one of them passes the depth test everywhere.
Scene fill_scene() {
    Scene scene;
    scene.camera = Camera::look_at(Vec3(0.0f), Vec3(0, 0, -1), Vec3(0, 1, 0), 90.0f);
    scene.camera.near_clip = 0.1f;
    scene.camera.far_clip = 100.0f;
    Light light;
    light.position = Vec3(0, 0, 1);
    scene.lights.push_back(light);
    for (int i = 0; i < 16; ++i) {
        float z = -20.0f + float(i);
        float half = -z * 2.0f;  // wider than the 90° view at that depth
        Instance inst;
        inst.kind = ShapeKind::kPolygon;
        inst.shape = scene.add_polygon({Vec3(-half, -half, z), Vec3(half, -half, z),
                                        Vec3(half, half, z), Vec3(-half, half, z)});
        scene.instances.push_back(inst);
    }
    return scene;
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 5, width = 1920, height = 1080, nu = 1000, nv = 500;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--runs" && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else if (a == "--width" && i + 1 < argc)
            width = std::atoi(argv[++i]);
        else if (a == "--height" && i + 1 < argc)
            height = std::atoi(argv[++i]);
        else if (a == "--torus" && i + 2 < argc)
            nu = std::atoi(argv[++i]), nv = std::atoi(argv[++i]);
        else {
            fmt::print(stderr,
                       "usage: raster_bench [--runs N] [--width W] [--height H] [--torus NU NV]\n");
            return 2;
        }
    }
    Scene torus = torus_scene(nu, nv), quads = fill_scene();
    const double triangles = 2.0 * nu * nv, pixels = 16.0 * width * height;
    fmt::print("# glint rasterizer, {}x{}, medians of {} runs\n\n", width, height, runs);
    fmt::print("| measure | 1 thread | 2 threads |\n|---|---|---|\n");
    constexpr int kMsaa[] = {1, 4, 8};
    double frame[3][2], fill[3][2];
    for (int m = 0; m < 3; ++m) {
        RasterSettings settings{width, height, true};
        settings.msaa = kMsaa[m];
        for (int t = 0; t < 2; ++t) {
            ThreadLimit limit(t + 1);
            frame[m][t] = median_seconds(torus, settings, runs);
            fill[m][t] = median_seconds(quads, settings, runs);
        }
    }
    fmt::print("| torus frame time, per-pixel lighting + exp fog (ms) | {:.1f} | {:.1f} |\n",
               frame[0][0] * 1e3, frame[0][1] * 1e3);
    fmt::print("| torus triangles (M/s) | {:.2f} | {:.2f} |\n", triangles / frame[0][0] * 1e-6,
               triangles / frame[0][1] * 1e-6);
    fmt::print("| fill rate, 16 full-screen quads (Mpixels/s) | {:.1f} | {:.1f} |\n",
               pixels / fill[0][0] * 1e-6, pixels / fill[0][1] * 1e-6);
    // One shadowed point light (a cube of 1024² faces, hard), maps drawn every frame.
    double shadowed[2], mean_red[2];
    for (int t = 0; t < 2; ++t) {
        ThreadLimit limit(t + 1);
        RasterSettings settings{width, height, true};
        settings.shadows = ShadowFilter::kHard;
        settings.shadow_map_size = 1024;
        shadowed[t] = median_seconds(torus, settings, runs, &mean_red[1]);
    }
    median_seconds(torus, RasterSettings{width, height, true}, 1, &mean_red[0]);
    fmt::print(
        "| torus frame time, shadowed: cube map 6 x 1024², drawn every frame (ms) | {:.1f} | "
        "{:.1f} |\n",
        shadowed[0] * 1e3, shadowed[1] * 1e3);
    fmt::print("| mean 8-bit red, unshadowed / shadowed | {:.2f} | {:.2f} |\n", mean_red[0],
               mean_red[1]);
    for (int m = 1; m < 3; ++m) {
        fmt::print(
            "| torus frame time, MSAA {}x (ms; x one sample) | {:.1f} ({:.2f}x) | {:.1f} "
            "({:.2f}x) |\n",
            kMsaa[m], frame[m][0] * 1e3, frame[m][0] / frame[0][0], frame[m][1] * 1e3,
            frame[m][1] / frame[0][1]);
        fmt::print(
            "| fill rate, MSAA {}x (Mpixels/s; x one sample) | {:.1f} ({:.2f}x) | {:.1f} "
            "({:.2f}x) |\n",
            kMsaa[m], pixels / fill[m][0] * 1e-6, fill[0][0] / fill[m][0],
            pixels / fill[m][1] * 1e-6, fill[0][1] / fill[m][1]);
    }
    return 0;
}
