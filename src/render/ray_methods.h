#pragma once

#include "film/image.h"
#include "render/render_request.h"

namespace glint {

// The method table's entries for the ray tracer's integrators: normals, depth, raycast and
// whitted (one value per camera ray), path and light (progressive), mlt.
Image render_ray_integrator(const RenderRequest& request, RenderStatus& status);
Image render_progressive_integrator(const RenderRequest& request, RenderStatus& status);
Image render_metropolis(const RenderRequest& request, RenderStatus& status);

}  // namespace glint
