// Many lights: forward against deferred shading (a G-buffer lit in one pass, lights culled per
// tile and depth slice) on a town of 2,000 boxes under 0, 1,000 and 10,000 point lights of
// finite range, seen from above at an angle, on 1 and 2 threads. Per light count: frame times
// (medians of --runs frames after a first), deferred's speed-up, the lights shaded per pixel
// against those that reach it, and whether the two images are the same (bench/README.md).
//   lights_bench [--runs N] [--width W] [--height H] [--range R]
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/thread_limit.h"
#include "raster/raster_renderer.h"

namespace {

using namespace glint;
using Clock = std::chrono::steady_clock;

Scene town(int lights, float range) {
    Scene scene;
    Rng rng(11, 5);
    Material ground, walls;
    ground.set_base_color(Color(0.5f));
    ground.specular = Color(0.2f);
    ground.shininess = 16.0f;
    walls.set_base_color(Color(0.7f, 0.6f, 0.5f));
    const int32_t ground_material = scene.add_material(ground);
    const int32_t wall_material = scene.add_material(walls);
    auto add = [&](Vec3 min, Vec3 max, int32_t material) {
        Instance inst;
        inst.kind = ShapeKind::kBox;
        inst.shape = uint32_t(scene.boxes.size());
        scene.boxes.push_back({min, max});
        inst.material = material;
        scene.instances.push_back(inst);
    };
    add(Vec3(-100.0f, -1.0f, -100.0f), Vec3(100.0f, 0.0f, 100.0f), ground_material);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 at(rng.next_float() * 190.0f - 95.0f, 0.0f, rng.next_float() * 190.0f - 95.0f);
        const Vec3 size(1.0f + 3.0f * rng.next_float(), 1.0f + 8.0f * rng.next_float(),
                        1.0f + 3.0f * rng.next_float());
        add(at, at + size, wall_material);
    }
    for (int i = 0; i < lights; ++i) {
        Light light;
        light.position = Vec3(rng.next_float() * 200.0f - 100.0f, 0.2f + 4.0f * rng.next_float(),
                              rng.next_float() * 200.0f - 100.0f);
        light.color = Color(rng.next_float(), rng.next_float(), 0.6f);
        light.intensity = 3.0f;
        light.range = range * (0.5f + rng.next_float());
        scene.lights.push_back(light);
    }
    scene.ambient_light = Color(0.03f);
    scene.camera = Camera::look_at(Vec3(0.0f, 60.0f, 110.0f), Vec3(0.0f, 0.0f, 10.0f),
                                   Vec3(0.0f, 1.0f, 0.0f), 50.0f);
    scene.camera.near_clip = 0.5f;
    scene.camera.far_clip = 500.0f;
    return scene;
}

struct Timed {
    double seconds;
    Image image;
    LightCullingStats culling;
};

Timed frames(const Scene& scene, RasterSettings settings, RasterPipeline pipeline, int runs) {
    settings.pipeline = pipeline;
    RasterRenderer renderer(scene, settings);
    renderer.render(scene.camera, RasterShading::kPhong);
    std::vector<double> times;
    Image image;
    for (int run = 0; run < runs; ++run) {
        const auto start = Clock::now();
        const Image& frame = renderer.render(scene.camera, RasterShading::kPhong);
        times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
        if (run == 0) image = frame;
    }
    std::sort(times.begin(), times.end());
    return {times[times.size() / 2], image, renderer.light_culling()};
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 3, width = 960, height = 540;
    float range = 4.0f;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--runs" && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else if (a == "--width" && i + 1 < argc)
            width = std::atoi(argv[++i]);
        else if (a == "--height" && i + 1 < argc)
            height = std::atoi(argv[++i]);
        else if (a == "--range" && i + 1 < argc)
            range = float(std::atof(argv[++i]));
        else {
            fmt::print(stderr,
                       "usage: lights_bench [--runs N] [--width W] [--height H] [--range R]\n");
            return 2;
        }
    }
    fmt::print("# forward and deferred shading, {}x{}, light range {}-{}, medians of {} runs\n\n",
               width, height, 0.5f * range, 1.5f * range, runs);
    fmt::print(
        "| lights | threads | forward (ms) | deferred (ms) | deferred speed-up | lights shaded "
        "per pixel | lights reaching it | images |\n|---|---|---|---|---|---|---|---|\n");
    for (const int lights : {0, 1000, 10000}) {
        const Scene scene = town(lights, range);
        for (int threads = 1; threads <= 2; ++threads) {
            ThreadLimit limit(threads);
            RasterSettings settings{width, height, true};
            const Timed forward = frames(scene, settings, RasterPipeline::kForward, runs);
            const Timed deferred = frames(scene, settings, RasterPipeline::kDeferred, runs);
            const bool same = std::memcmp(forward.image.pixels.data(), deferred.image.pixels.data(),
                                          forward.image.pixels.size() * sizeof(Color)) == 0;
            const double pixels = double(std::max<uint64_t>(1, deferred.culling.pixels));
            fmt::print("| {} | {} | {:.1f} | {:.1f} | {:.2f}x | {:.2f} | {:.2f} | {} |\n", lights,
                       threads, forward.seconds * 1e3, deferred.seconds * 1e3,
                       forward.seconds / deferred.seconds,
                       double(deferred.culling.light_evaluations) / pixels,
                       double(deferred.culling.lights_in_range) / pixels,
                       same ? "bit-identical" : "differ");
        }
    }
    return 0;
}
