#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/progress.h"
#include "film/image.h"
#include "film/partial_film.h"
#include "film/pass_moments.h"

namespace glint {

// How a progressive render keeps and shows its state while it runs.
struct ProgressiveOptions {
    std::string checkpoint_path;                // empty: no checkpoints
    double checkpoint_every = -1.0;             // seconds between checkpoints (0: after every pass)
    bool resume = false;                        // start from checkpoint_path's film
    double preview_every = -1.0;                // seconds between calls of `preview`
    std::function<void(const Image&)> preview;  // receives the running image
    std::function<bool()> stop_requested;       // checked after every pass (Ctrl-C)
    PassMoments* moments = nullptr;             // receives every pass rendered (variance)
};

// One pass's estimate of the image: one camera sample per pixel (camera_ray_passes.h) or one
// light path per pixel's worth of splats; valid until the next call. Pass p must draw its
// random numbers from streams that depend only on the seed, p and the pixel (or path).
using PassFunction = std::function<const Image&(uint32_t pass)>;

// Renders the passes of `wanted` that `film` does not hold yet, in order, adding each to it
// (exactly: the film is the same whatever passes came before, from which checkpoint or part).
// Saves `film` to options.checkpoint_path as asked, and when a stop is requested; true when all
// of `wanted` is in.
bool render_passes(PartialFilm& film, const ShareSet& wanted, const PassFunction& pass,
                   Progress* progress, const ProgressiveOptions& options);

}  // namespace glint
