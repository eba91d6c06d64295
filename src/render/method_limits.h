#pragma once

#include "core/diagnostics.h"
#include "render/render_settings.h"
#include "scene/scene.h"

namespace glint {

// What the chosen method cannot show of this scene, warned once each so that nothing is dropped
// silently: the rasterizer draws refracting materials (transmission, KHR_materials_volume)
// opaque.
void report_method_limits(const Scene& scene, const RenderSettings& settings,
                          Diagnostics& diagnostics);

}  // namespace glint
