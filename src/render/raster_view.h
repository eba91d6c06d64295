#pragma once

#include "film/image.h"
#include "render/render_request.h"

namespace glint {

// The method table's entry for `raster`: the scene drawn by the software rasterizer behind
// visibility culling (settings.cull), with the culling's statistics, overlay and map. The whole
// frame is drawn whatever bands are asked for (a frame takes milliseconds; a farm splits frame
// sequences instead).
void render_raster_view(const RenderRequest& request, PartialFilm& film, RenderStatus& status);

}  // namespace glint
