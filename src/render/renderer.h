#pragma once

#include "core/progress.h"
#include "film/image.h"
#include "render/render_request.h"

namespace glint {

// Throws InputError when an image of this size cannot be held in memory; called before any
// allocation so that a typo like --width 60000 fails at once instead of thrashing.
void check_image_fits(int width, int height, int samples_per_pixel);

// Renders the scene by settings.method, through the method table. The result depends only on
// the scene and the settings (seed included), never on the thread count. Progressive methods
// take `progressive`'s checkpoints and previews.
Image render(const Scene& scene, const RenderSettings& settings, Progress* progress = nullptr,
             const ProgressiveOptions& progressive = {}, RenderStatus* status = nullptr);

}  // namespace glint
