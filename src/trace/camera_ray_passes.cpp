#include "trace/camera_ray_passes.h"

#include <tbb/parallel_for.h>

#include "trace/pixel_loop.h"

namespace glint {

CameraRayPasses::CameraRayPasses(const RenderContext& context, CameraRayIntegrator integrator)
    : ctx_(context),
      integrator_(integrator),
      camera_(context.scene.camera, context.settings.width, context.settings.height),
      film_(context.settings.width, context.settings.height, context.settings.filter) {}

const Image& CameraRayPasses::operator()(uint32_t pass) {
    render_pixel_pass(camera_, ctx_.settings, pass, film_,
                      [&](const Ray& ray, SampleStream& samples, uint64_t stream) {
                          return integrator_(ctx_, ray, samples, stream);
                      });
    return film_.samples();
}

LightTracingPasses::LightTracingPasses(const RenderContext& context)
    : ctx_(context),
      tracer_(context),
      film_(context.settings.width, context.settings.height, context.settings.filter) {}

const Image& LightTracingPasses::operator()(uint32_t pass) {
    const uint64_t paths = uint64_t(film_.width()) * uint64_t(film_.height());
    film_.clear_splats();
    tbb::parallel_for(0, kSplatLanes, [&](int lane) {
        auto [first, last] = lane_range(lane, paths);
        tracer_.trace(uint64_t(pass) * paths + first, last - first, ctx_.settings.seed, film_,
                      lane);
    });
    return film_.sum_splats();
}

}  // namespace glint
