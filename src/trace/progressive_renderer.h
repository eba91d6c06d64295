#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/progress.h"
#include "film/image.h"
#include "scene/scene.h"
#include "trace/trace_settings.h"

namespace glint {

// How a progressive render keeps and shows its state while it runs.
struct ProgressiveOptions {
    std::string checkpoint_path;                // empty: no checkpoints
    double checkpoint_every = -1.0;             // seconds between checkpoints (0: after every pass)
    bool resume = false;                        // continue from checkpoint_path
    double preview_every = -1.0;                // seconds between calls of `preview`
    std::function<void(const Image&)> preview;  // receives the running image
    std::function<bool()> stop_requested;       // checked after every pass (Ctrl-C)
};

struct ProgressiveResult {
    Image image;
    uint32_t passes = 0;    // passes in the image (resumed ones included)
    bool complete = false;  // all settings.samples_per_pixel passes are in
};

// One pass's estimate of the image: one camera sample per pixel (camera_ray_passes.h) or one
// light path per pixel's worth of splats; valid until the next call. Pass p must draw its
// random numbers from streams that depend only on the seed, p and the pixel (or path).
using PassFunction = std::function<const Image&(uint32_t pass)>;

// Renders settings.samples_per_pixel passes, accumulating them into a double-precision film:
// the image after any number of passes is the same for any thread count, and a render resumed
// from a checkpoint is bit for bit the render that was never interrupted. `method` names what
// renders the passes, for the checkpoint's fingerprint (with the scene and the settings). A
// checkpoint is also written when a stop is requested.
ProgressiveResult render_progressive(const Scene& scene, const TraceSettings& settings,
                                     const std::string& method, const PassFunction& pass,
                                     Progress* progress, const ProgressiveOptions& options);

}  // namespace glint
