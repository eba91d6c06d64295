#include "render/ray_methods.h"

#include <fmt/core.h>

#include "trace/camera_ray_passes.h"
#include "trace/integrator.h"
#include "trace/mlt_renderer.h"
#include "trace/progressive_renderer.h"
#include "trace/render_context.h"

namespace glint {

namespace {

Image progressive_image(const RenderRequest& request, const TraceSettings& settings,
                        const PassFunction& pass, RenderStatus& status) {
    const char* method = method_info(request.settings.method).name;
    ProgressiveResult result = render_progressive(request.scene, settings, method, pass,
                                                  request.progress, request.progressive);
    status.complete = result.complete;
    status.done = fmt::format("{} of {} passes", result.passes, settings.samples_per_pixel);
    result.image.content = method_info(request.settings.method).output;
    return std::move(result.image);
}

}  // namespace

Image render_ray_integrator(const RenderRequest& request, RenderStatus& status) {
    const TraceSettings settings = request.settings.trace();
    RenderContext context(request.scene, settings, *request.accelerator);
    CameraRayPasses passes(context, method_info(request.settings.method).camera_ray);
    return progressive_image(request, settings, std::ref(passes), status);
}

Image render_light_tracing(const RenderRequest& request, RenderStatus& status) {
    const TraceSettings settings = request.settings.trace();
    RenderContext context(request.scene, settings, *request.accelerator);
    LightTracingPasses passes(context);
    return progressive_image(request, settings, std::ref(passes), status);
}

Image render_metropolis(const RenderRequest& request, RenderStatus& status) {
    RenderContext context(request.scene, request.settings.trace(), *request.accelerator);
    MltStatistics stats;
    Image image = render_mlt(context, request.progress, &stats, request.progressive.stop_requested);
    status.complete = stats.complete();
    status.done = fmt::format("{} of {} rounds of mutations", stats.rounds, stats.planned_rounds);
    status.report = fmt::format(
        "mlt: normalisation b = {:.6g}, {} mutations, {:.1f}% accepted, {:.2f} s",
        stats.normalization, stats.mutations,
        stats.mutations ? 100.0 * double(stats.accepted) / double(stats.mutations) : 0.0,
        stats.seconds);
    return image;
}

}  // namespace glint
