#pragma once

#include "scene/tessellation.h"
#include "shading/fog.h"

namespace glint {

// Splits the triangles of a world-space batch until per-vertex fog (vertex_fog.h) is within
// `tolerance` of the per-pixel fog at the midpoint of every edge: by distance, so that a quad
// kilometres long is split finely near the eye, where the fog factor bends, and not at all
// where it is straight. Each edge is split or not by its two ends alone, and at the same
// point, so triangles that share an edge split it alike: no T-junctions, no cracks. Splitting
// stops at edges shorter than 10⁻⁴ of their distance from the eye (or 10⁻⁵ of their
// coordinates' magnitude).
TriangleBatch refine_for_vertex_fog(const TriangleBatch& batch, const FogSettings& fog,
                                    const FogView& view, float tolerance);

}  // namespace glint
