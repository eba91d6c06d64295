#pragma once

#include "trace/render_context.h"

namespace glint {

// Unidirectional path tracing of the rendering equation: at every vertex the emitted light
// (weighted against light sampling by the power heuristic), next-event estimation towards one
// light chosen by power (weighted against BSDF sampling), then a BSDF-sampled bounce; Russian
// roulette from the fourth vertex on; at most settings.max_depth bounces (0: emitters only, 1:
// direct lighting). With `next_event` false every light is found by BSDF sampling alone (the
// cross-check: both converge to the same image).
//
// `Samples` hands out the path's random numbers (next_1d, next_2d): a SampleStream for `path`,
// an MltSampler for `mlt`, whose mutations move through exactly these numbers.
template <typename Samples>
Color trace_path(const RenderContext& context, const Ray& camera_ray, Samples& samples,
                 bool next_event);

}  // namespace glint
