#include "render/ray_methods.h"

#include <fmt/core.h>

#include <memory>

#include "accel/accelerator.h"
#include "trace/camera_ray_image.h"
#include "trace/integrator.h"
#include "trace/mlt_renderer.h"
#include "trace/progressive_renderer.h"
#include "trace/render_context.h"

namespace glint {

namespace {

RayIntegrator ray_integrator(Method method) {
    switch (method) {
        case Method::kDepth:
            return RayIntegrator::kDepth;
        case Method::kRaycast:
            return RayIntegrator::kRaycast;
        case Method::kWhitted:
            return RayIntegrator::kWhitted;
        default:
            return RayIntegrator::kNormals;
    }
}

}  // namespace

Image render_ray_integrator(const RenderRequest& request, RenderStatus&) {
    const TraceSettings settings = request.settings.trace();
    std::unique_ptr<Accelerator> accelerator =
        make_accelerator(request.scene, request.settings.accelerator);
    RenderContext context(request.scene, settings, *accelerator);
    const RayIntegrator kind = ray_integrator(request.settings.method);
    return render_camera_rays(
        request.scene, settings, request.progress, integrator_content(kind),
        [&](const Ray& ray, Rng& rng) { return integrate(kind, context, ray, rng); });
}

Image render_progressive_integrator(const RenderRequest& request, RenderStatus& status) {
    std::unique_ptr<Accelerator> accelerator =
        make_accelerator(request.scene, request.settings.accelerator);
    RenderContext context(request.scene, request.settings.trace(), *accelerator);
    const ProgressiveIntegrator kind = request.settings.method == Method::kLight
                                           ? ProgressiveIntegrator::kLight
                                           : ProgressiveIntegrator::kPath;
    ProgressiveResult result =
        render_progressive(context, kind, request.progress, request.progressive);
    status.complete = result.complete;
    status.passes = result.passes;
    return std::move(result.image);
}

Image render_metropolis(const RenderRequest& request, RenderStatus& status) {
    std::unique_ptr<Accelerator> accelerator =
        make_accelerator(request.scene, request.settings.accelerator);
    RenderContext context(request.scene, request.settings.trace(), *accelerator);
    MltStatistics stats;
    Image image = render_mlt(context, request.progress, &stats);
    status.report = fmt::format(
        "mlt: normalisation b = {:.6g}, {} mutations, {:.1f}% accepted, {:.2f} s",
        stats.normalization, stats.mutations,
        stats.mutations ? 100.0 * double(stats.accepted) / double(stats.mutations) : 0.0,
        stats.seconds);
    return image;
}

}  // namespace glint
