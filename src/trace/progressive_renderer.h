#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/progress.h"
#include "film/image.h"
#include "trace/render_context.h"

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

// The integrators that render in passes of one sample (or light path) per pixel.
enum class ProgressiveIntegrator {
    kPath,   // Monte Carlo path tracing with next-event estimation and MIS
    kLight,  // light tracing: paths from the lights, splatted through the camera
};

struct ProgressiveResult {
    Image image;
    uint32_t passes = 0;    // passes in the image (resumed ones included)
    bool complete = false;  // all settings.samples_per_pixel passes are in
};

// Renders `path` or `light` in passes of one sample per pixel (one light path per pixel for
// `light`), accumulating into a double-precision film. Pass p draws its random numbers from
// streams that depend only on the seed, p and the pixel (or path), so the image after any number
// of passes is the same for any thread count, and a render resumed from a checkpoint is bit for
// bit the render that was never interrupted. A checkpoint is also written when a stop is
// requested.
ProgressiveResult render_progressive(const RenderContext& context, ProgressiveIntegrator kind,
                                     Progress* progress, const ProgressiveOptions& options);

}  // namespace glint
