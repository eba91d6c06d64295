#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "accel/accelerator.h"
#include "core/progress.h"
#include "film/image.h"
#include "film/image_layers.h"
#include "render/render_settings.h"
#include "scene/scene.h"
#include "trace/progressive_renderer.h"
#include "visibility/culler.h"

namespace glint {

// One render: the scene, how to render it, and where its progress and checkpoints go.
struct RenderRequest {
    const Scene& scene;
    const RenderSettings& settings;
    Progress* progress = nullptr;
    const ProgressiveOptions& progressive;
    const ShareSet& shares;  // of the job (render/render_job.h): what to add to the film
    const Accelerator* accelerator = nullptr;  // over the scene, for methods that need one
};

// What a render tells besides its image.
struct RenderStatus {
    bool complete = true;            // false after a requested stop (interruptible methods)
    std::string done;                // how much it rendered: "12 of 64 passes"
    std::string report;              // what mlt and radiosity tell about their run (one line)
    std::optional<CullStats> cull;   // raster: the frame's visibility culling
    std::optional<Image> level_map;  // raster with settings.level_map
    // settings.aovs but variance, whole-frame (render_with_aovs crops them and adds variance).
    std::vector<ImageLayer> aovs;
};

}  // namespace glint
