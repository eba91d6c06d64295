#pragma once

#include "core/diagnostics.h"
#include "render/render_settings.h"
#include "scene/scene.h"

namespace glint {

// Throws InputError where `method` cannot render through `camera` at all: equirectangular in
// the rasterizing methods, anything but a pinhole in light tracing.
void check_camera_supported(const Camera& camera, Method method);

// What the chosen method cannot show of this scene, warned once each so that nothing is dropped
// silently: the rasterizer draws refracting materials (transmission, KHR_materials_volume)
// opaque, thin lenses as pinholes; an orthographic camera culls by its frustum only.
void report_method_limits(const Scene& scene, const RenderSettings& settings,
                          Diagnostics& diagnostics);

}  // namespace glint
