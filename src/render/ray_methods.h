#pragma once

#include "film/image.h"
#include "render/render_request.h"

namespace glint {

// The method table's entries for the ray tracer's integrators: those that give each camera ray
// its value (the row's `camera_ray`: normals, depth, raycast, whitted, path) and light tracing,
// all progressive through the one pixel loop and film; and mlt.
void render_ray_integrator(const RenderRequest& request, PartialFilm& film, RenderStatus& status);
void render_light_tracing(const RenderRequest& request, PartialFilm& film, RenderStatus& status);
void render_metropolis(const RenderRequest& request, PartialFilm& film, RenderStatus& status);

}  // namespace glint
