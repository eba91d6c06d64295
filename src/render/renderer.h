#pragma once

#include "core/progress.h"
#include "film/image.h"
#include "film/image_layers.h"
#include "render/render_request.h"

namespace glint {

// Throws InputError when an image of this size cannot be held in memory; called before any
// allocation so that a typo like --width 60000 fails at once instead of thrashing.
void check_image_fits(int width, int height, int samples_per_pixel);

// Throws InputError unless settings.crop is whole or a non-empty region inside the image.
void check_crop(const RenderSettings& settings);

// Renders the scene by settings.method, through the method table. The result depends only on
// the scene and the settings (seed included), never on the thread count. Progressive methods
// take `progressive`'s checkpoints and previews. With settings.crop, the image is that region.
Image render(const Scene& scene, const RenderSettings& settings, Progress* progress = nullptr,
             const ProgressiveOptions& progressive = {}, RenderStatus* status = nullptr);

// An image with its AOV layers (settings.aovs, in the order of Aov), cropped alike.
struct RenderOutput {
    Image image;
    std::vector<ImageLayer> layers;
};

// render() and the layers settings.aovs asks for. Throws InputError for AOVs the method does
// not have: all but the ray methods', variance but the passes methods'.
RenderOutput render_with_aovs(const Scene& scene, const RenderSettings& settings,
                              Progress* progress = nullptr,
                              const ProgressiveOptions& progressive = {},
                              RenderStatus* status = nullptr);
// render_with_aovs' check, before any work.
void check_aovs(const RenderSettings& settings);

}  // namespace glint
