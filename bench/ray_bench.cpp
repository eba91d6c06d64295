// Ray-casting throughput of glint's BVH against Embree, in one run on the same rays:
// build time, and million rays per second for coherent (primary, 1024×1024 pinhole) and
// incoherent (uniform random origins in the bounds, uniform random directions) rays,
// closest-hit and any-hit, on 1 and 2 threads. Each figure is the median of --runs runs.
//   ray_bench [--runs N] [--rays N] [--torus NU NV]
// The procedural mesh is documented in bench/README.md.
#include <fmt/core.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "accel/bvh_accelerator.h"
#include "accel/embree_accelerator.h"
#include "core/rng.h"
#include "io/obj_loader.h"
#include "support/bumpy_torus.h"
#include "trace/camera_rays.h"

namespace {

using namespace glint;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

std::vector<Ray> primary_rays(const Scene& scene) {
    const int n = 1024;
    CameraRays camera(scene.camera, n, n);
    std::vector<Ray> rays;
    rays.reserve(size_t(n) * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) rays.push_back(camera.generate(Vec2(x + 0.5f, y + 0.5f)));
    return rays;
}

std::vector<Ray> random_rays(const Scene& scene, size_t count) {
    Bounds3 b = scene.finite_bounds();
    Rng rng(1, 7);
    std::vector<Ray> rays;
    rays.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        Vec3 origin =
            b.min + Vec3(rng.next_float(), rng.next_float(), rng.next_float()) * b.extent();
        float z = 1.0f - 2.0f * rng.next_float(), phi = 2.0f * kPi * rng.next_float();
        float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
        rays.push_back(Ray{origin, Vec3(s * std::cos(phi), s * std::sin(phi), z), 0.0f, kInfinity});
    }
    return rays;
}

// Million rays per second, one query per ray, rays split in chunks across the threads.
double mrays_per_second(const Accelerator& accel, const std::vector<Ray>& rays, bool any_hit,
                        int runs) {
    std::vector<double> rates;
    std::vector<uint8_t> found(rays.size());
    for (int run = 0; run < runs; ++run) {
        auto start = Clock::now();
        tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 1024),
                          [&](const tbb::blocked_range<size_t>& r) {
                              for (size_t i = r.begin(); i < r.end(); ++i) {
                                  if (any_hit) {
                                      found[i] = accel.occluded(rays[i]);
                                  } else {
                                      Hit hit;
                                      found[i] = accel.intersect(rays[i], hit);
                                  }
                              }
                          });
        rates.push_back(double(rays.size()) / seconds_since(start) * 1e-6);
    }
    return median(rates);
}

void run_scene(const std::string& name, const Scene& scene, size_t incoherent_count, int runs) {
    fmt::print("\n## {} ({} triangles)\n\n", name, scene.counts().triangles);
    std::vector<Ray> coherent = primary_rays(scene),
                     incoherent = random_rays(scene, incoherent_count);
    fmt::print(
        "| measure | threads | glint BVH | Embree | glint / Embree |\n|---|---|---|---|---|\n");
    for (int threads : {1, 2}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
        std::vector<double> build_ours, build_embree;
        for (int run = 0; run < runs; ++run) {
            auto start = Clock::now();
            BvhAccelerator ours(scene);
            build_ours.push_back(seconds_since(start));
            start = Clock::now();
            EmbreeAccelerator embree(scene);
            build_embree.push_back(seconds_since(start));
        }
        double bo = median(build_ours), be = median(build_embree);
        fmt::print("| build time (ms) | {} | {:.1f} | {:.1f} | {:.2f} (time) |\n", threads,
                   bo * 1e3, be * 1e3, bo / be);
        BvhAccelerator ours(scene);
        EmbreeAccelerator embree(scene);
        struct Case {
            const char* label;
            const std::vector<Ray>* rays;
            bool any_hit;
        };
        for (const Case& c : {Case{"coherent closest-hit (Mrays/s)", &coherent, false},
                              Case{"coherent any-hit (Mrays/s)", &coherent, true},
                              Case{"incoherent closest-hit (Mrays/s)", &incoherent, false},
                              Case{"incoherent any-hit (Mrays/s)", &incoherent, true}}) {
            double o = mrays_per_second(ours, *c.rays, c.any_hit, runs);
            double e = mrays_per_second(embree, *c.rays, c.any_hit, runs);
            fmt::print("| {} | {} | {:.2f} | {:.2f} | {:.2f} |\n", c.label, threads, o, e, o / e);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 5, nu = 1000, nv = 500;
    size_t rays = 1 << 20;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--runs" && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else if (a == "--rays" && i + 1 < argc)
            rays = size_t(std::max(1, std::atoi(argv[++i])));
        else if (a == "--torus" && i + 2 < argc)
            nu = std::atoi(argv[++i]), nv = std::atoi(argv[++i]);
        else {
            fmt::print(stderr, "usage: ray_bench [--runs N] [--rays N] [--torus NU NV]\n");
            return 2;
        }
    }
    fmt::print("# glint BVH vs Embree {}.{}.{}: medians of {} runs\n", RTC_VERSION_MAJOR,
               RTC_VERSION_MINOR, RTC_VERSION_PATCH, runs);

    Scene cornell;
    Diagnostics diagnostics;
    load_obj(std::string(GLINT_SHARED_DIR) + "/scenes/cornell-box/cornell-box.obj", ImportOptions{},
             cornell, diagnostics);
    cornell.camera =
        Camera::look_at(Vec3(278, 273, -800), Vec3(278, 273, 0), Vec3(0, 1, 0), 39.3077f);
    run_scene("Cornell box", cornell, rays, runs);

    Scene torus;
    torus.meshes.push_back(make_bumpy_torus(nu, nv));
    Instance inst;
    inst.kind = ShapeKind::kMesh;
    torus.instances.push_back(inst);
    torus.camera = Camera::look_at(Vec3(0, 2.2f, 2.2f), Vec3(0.0f), Vec3(0, 1, 0), 50.0f);
    run_scene(fmt::format("bumpy torus {}x{}", nu, nv), torus, rays, runs);
    return 0;
}
