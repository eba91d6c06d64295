#pragma once

#include <cstdint>

#include "film/film.h"
#include "trace/camera_rays.h"
#include "trace/integrator.h"
#include "trace/light_tracer.h"
#include "trace/render_context.h"

namespace glint {

// The passes of an integrator that gives each camera ray its value (integrator.h), through the
// one pixel loop (pixel_loop.h). A PassFunction.
class CameraRayPasses {
  public:
    CameraRayPasses(const RenderContext& context, CameraRayIntegrator integrator);
    const Image& operator()(uint32_t pass);

  private:
    const RenderContext& ctx_;
    CameraRayIntegrator integrator_;
    CameraRays camera_;
    Film film_;
};

// The passes of light tracing: one light path per pixel per pass, split into the film's lanes,
// each vertex connected to the camera and splatted. A PassFunction. What no light path can
// bring to the camera — the environment seen directly (infinitely far, the camera a pinhole)
// and unlit surfaces (KHR_materials_unlit: they show their base colour, not light) — is added
// from one camera ray per pixel per pass.
class LightTracingPasses {
  public:
    explicit LightTracingPasses(const RenderContext& context);
    const Image& operator()(uint32_t pass);

  private:
    const RenderContext& ctx_;
    LightTracer tracer_;
    Film film_;
    CameraRays camera_;
    Film environment_film_;
    bool camera_pass_;  // the scene has an environment or an unlit material
};

}  // namespace glint
