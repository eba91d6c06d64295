#pragma once

#include <optional>
#include <string>

#include "accel/accelerator.h"
#include "core/progress.h"
#include "film/image.h"
#include "scene/scene.h"
#include "trace/progressive_renderer.h"
#include "visibility/culler.h"

namespace glint {

// Throws InputError when an image of this size cannot be held in memory; called before any
// allocation so that a typo like --width 1000000 fails at once instead of thrashing.
void check_image_fits(int width, int height, int samples_per_pixel);

// Renders the scene with scene.settings on `threads` threads (0: all cores). The result depends
// only on the scene and its settings (seed included), never on the thread count. `path` and
// `light` render progressively with `progressive`'s checkpoints and previews; `status` (when
// given) tells how many passes the image holds and whether that is all of them (not after a
// requested stop).
struct RenderStatus {
    bool complete = true;
    uint32_t passes = 0;             // progressive integrators only
    std::string report;              // what mlt and radiosity tell about their run (one line each)
    std::optional<CullStats> cull;   // raster: the frame's visibility culling
    std::optional<Image> level_map;  // raster with settings.level_map
};
Image render(const Scene& scene, int threads, Progress* progress,
             AcceleratorKind accelerator = AcceleratorKind::kEmbree,
             const ProgressiveOptions& progressive = {}, RenderStatus* status = nullptr);

}  // namespace glint
