#pragma once

#include "film/image.h"
#include "render/render_request.h"

namespace glint {

// The method table's entry for `raster`: the scene drawn by the software rasterizer behind
// visibility culling (settings.cull), with the culling's statistics, overlay and map.
Image render_raster_view(const RenderRequest& request, RenderStatus& status);

}  // namespace glint
