#pragma once

#include <functional>

#include "core/progress.h"
#include "core/ray.h"
#include "core/rng.h"
#include "film/image.h"
#include "scene/scene.h"
#include "trace/trace_settings.h"

namespace glint {

// The value of one camera ray, drawing any further random numbers from `rng`.
using RayRadiance = std::function<Color(const Ray& ray, Rng& rng)>;

// An image of settings.samples_per_pixel camera rays per pixel from the scene's camera, each
// pixel the mean of its rays: one ray through the centre, or N-rooks (Latin hypercube)
// stratified positions, which stratify both axes for any count. Tiles run in parallel, each
// pixel with its own stream, so the image does not depend
// on the thread count.
Image render_camera_rays(const Scene& scene, const TraceSettings& settings, Progress* progress,
                         ImageContent content, const RayRadiance& radiance);

}  // namespace glint
