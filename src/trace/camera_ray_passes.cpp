#include "trace/camera_ray_passes.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "shading/material_texels.h"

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
      film_(context.settings.width, context.settings.height, context.settings.filter),
      camera_(context.scene.camera, context.settings.width, context.settings.height),
      environment_film_(context.settings.width, context.settings.height, context.settings.filter),
      camera_pass_(context.environment.luminance_integral() > 0.0 ||
                   std::any_of(context.scene.materials.begin(), context.scene.materials.end(),
                               [](const Material& m) { return m.unlit; })) {}

const Image& LightTracingPasses::operator()(uint32_t pass) {
    const uint64_t paths = uint64_t(film_.width()) * uint64_t(film_.height());
    film_.clear_splats();
    tbb::parallel_for(0, kSplatLanes, [&](int lane) {
        auto [first, last] = lane_range(lane, paths);
        tracer_.trace(uint64_t(pass) * paths + first, last - first, ctx_.settings.seed, film_,
                      lane);
    });
    film_.sum_splats();
    Image& image = film_.samples();
    if (camera_pass_) {
        const Scene& scene = ctx_.scene;
        render_pixel_pass(camera_, ctx_.settings, pass, environment_film_,
                          [&](const Ray& ray, SampleStream&, uint64_t) {
                              Hit hit;
                              if (!ctx_.accelerator.intersect(ray, hit))
                                  return ctx_.environment.radiance(ray.direction);
                              const Material& m = scene.materials[size_t(hit.material)];
                              if (!m.unlit) return Color(0.0f);
                              return m.base_color *
                                     base_color_texel(m, scene.textures, hit.surface);
                          });
        const Image& seen = environment_film_.samples();
        for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] += seen.pixels[i];
    }
    return image;
}

}  // namespace glint
