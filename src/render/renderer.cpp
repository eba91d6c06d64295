#include "render/renderer.h"

#include <fmt/core.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <optional>

#include "core/error.h"
#include "raster/raster_renderer.h"
#include "render/radiosity_views.h"
#include "trace/camera_ray_image.h"
#include "trace/integrator.h"
#include "trace/mlt_renderer.h"
#include "visibility/debug_views.h"

namespace glint {

namespace {

std::string fmt_resolution(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

// Meshes the scene into patches, solves, and shows the solution by raster or raycast.
Image render_radiosity(const Scene& scene, int threads, Progress* progress,
                       AcceleratorKind accelerator_kind, RenderStatus* status) {
    const RadiositySettings& settings = scene.settings.radiosity;
    RadiosityView view = parse_radiosity_view(settings.view);
    std::optional<tbb::global_control> limit;
    if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(threads));
    const float patch_size =
        settings.patch_size > 0.0f ? settings.patch_size : default_patch_size(scene);
    PatchMesh mesh = build_patch_mesh(scene, patch_size);
    Scene patches = patch_scene(mesh);
    std::unique_ptr<Accelerator> accelerator = make_accelerator(patches, accelerator_kind);
    RadiositySolution solution = solve_radiosity(mesh, scene, *accelerator, settings, progress);
    if (status)
        status->report = fmt::format(
            "radiosity: {} patches (size {:.4g}), {} shots, residual {:.3g}{}, {:.2f} s",
            mesh.patches.size(), patch_size, solution.shots, solution.residual,
            solution.converged ? "" : " (stopped at max_shots)", solution.seconds);
    return view == RadiosityView::kRaster
               ? draw_radiosity(scene, mesh, solution)
               : raycast_radiosity(scene, mesh, solution, *accelerator, threads);
}

}  // namespace

void check_image_fits(int width, int height, int samples_per_pixel) {
    constexpr int kMaxSide = 1 << 16;
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
        throw InputError(
            "", "resolution",
            fmt_resolution(width, height) + " is outside 1.." + std::to_string(kMaxSide));
    if (samples_per_pixel < 1)
        throw InputError("", "samples per pixel",
                         "must be at least 1, got " + std::to_string(samples_per_pixel));
    // The float film plus the 8-bit copy for PNG output must fit in half of physical memory.
    double bytes = double(width) * double(height) * (sizeof(Color) + 3.0);
    double memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
    if (memory > 0.0 && bytes > 0.5 * memory)
        throw InputError("", "resolution",
                         fmt_resolution(width, height) + " needs " +
                             std::to_string(int64_t(bytes / (1 << 20))) +
                             " MiB, more than half of this machine's memory");
}

Image render(const Scene& scene, int threads, Progress* progress, AcceleratorKind accelerator_kind,
             const ProgressiveOptions& progressive, RenderStatus* status) {
    if (status) *status = RenderStatus{};
    const RenderSettings& settings = scene.settings;
    check_image_fits(settings.width, settings.height, settings.samples_per_pixel);
    IntegratorKind kind = parse_integrator(settings.integrator);
    if (kind == IntegratorKind::kRaster) {
        std::optional<tbb::global_control> limit;
        if (threads > 0)
            limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(threads));
        RasterRenderer renderer(scene);
        VisibilityCuller culler(scene, renderer.triangle_counts());
        CullStats stats;
        const float aspect = float(settings.width) / float(settings.height);
        const std::vector<uint8_t>& draw =
            culler.cull(scene.camera, aspect, parse_cull_level(settings.cull), &stats);
        Image image = renderer.render(scene.camera, parse_raster_shading(settings.shading), &draw);
        if (settings.level_overlay) draw_level_overlay(image, scene.camera, scene.level, culler);
        if (status) {
            status->cull = stats;
            if (settings.level_map)
                status->level_map = level_map(scene.level, scene.camera, aspect, culler);
        }
        if (progress) progress->finish();
        return image;
    }
    if (kind == IntegratorKind::kRadiosity)
        return render_radiosity(scene, threads, progress, accelerator_kind, status);
    std::unique_ptr<Accelerator> accelerator = make_accelerator(scene, accelerator_kind);
    RenderContext context(scene, *accelerator);
    if (kind == IntegratorKind::kMlt) {
        MltStatistics stats;
        Image image = render_mlt(context, threads, progress, &stats);
        if (status)
            status->report = fmt::format(
                "mlt: normalisation b = {:.6g}, {} mutations, {:.1f}% accepted, {:.2f} s",
                stats.normalization, stats.mutations,
                stats.mutations ? 100.0 * double(stats.accepted) / double(stats.mutations) : 0.0,
                stats.seconds);
        return image;
    }
    if (kind == IntegratorKind::kPath || kind == IntegratorKind::kLight) {
        ProgressiveResult result =
            render_progressive(context, kind, threads, progress, progressive);
        if (status) {
            status->complete = result.complete;
            status->passes = result.passes;
        }
        return std::move(result.image);
    }
    return render_camera_rays(
        scene, threads, progress, integrator_content(kind),
        [&](const Ray& ray, Rng& rng) { return integrate(kind, context, ray, rng); });
}

}  // namespace glint
