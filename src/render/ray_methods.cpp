#include "render/ray_methods.h"

#include <fmt/core.h>

#include "trace/camera_ray_passes.h"
#include "trace/integrator.h"
#include "trace/mlt_renderer.h"
#include "trace/progressive_renderer.h"
#include "trace/render_context.h"

namespace glint {

namespace {

void add_passes(const RenderRequest& request, const PassFunction& pass, PartialFilm& film,
                RenderStatus& status) {
    status.complete =
        render_passes(film, request.shares, pass, request.progress, request.progressive);
    status.done = fmt::format("{} of {} passes", film.shares.count(),
                              request.shares.count() + film.shares.minus(request.shares).count());
}

}  // namespace

void render_ray_integrator(const RenderRequest& request, PartialFilm& film, RenderStatus& status) {
    const TraceSettings settings = request.settings.trace();
    RenderContext context(request.scene, settings, *request.accelerator);
    CameraRayPasses passes(context, method_info(request.settings.method).camera_ray);
    add_passes(request, std::ref(passes), film, status);
}

void render_light_tracing(const RenderRequest& request, PartialFilm& film, RenderStatus& status) {
    const TraceSettings settings = request.settings.trace();
    RenderContext context(request.scene, settings, *request.accelerator);
    LightTracingPasses passes(context);
    add_passes(request, std::ref(passes), film, status);
}

void render_metropolis(const RenderRequest& request, PartialFilm& film, RenderStatus& status) {
    RenderContext context(request.scene, request.settings.trace(), *request.accelerator);
    MltStatistics stats;
    render_mlt(context, request.shares, film, request.progress, &stats,
               request.progressive.stop_requested);
    status.complete = stats.complete();
    status.done = fmt::format("{} of {} rounds of mutations", stats.rounds, stats.planned_rounds);
    status.report = fmt::format(
        "mlt: normalisation b = {:.6g}, {} mutations, {:.1f}% accepted, {:.2f} s",
        stats.normalization, stats.mutations,
        stats.mutations ? 100.0 * double(stats.accepted) / double(stats.mutations) : 0.0,
        stats.seconds);
}

}  // namespace glint
