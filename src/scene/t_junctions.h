#pragma once

#include <cstddef>
#include <vector>

#include "scene/tessellation.h"

namespace glint {

// Where a corner of one triangle lies inside an edge of another — a lintel's lower corner on
// the side of the wall segment beside it — the two do not share that edge's ends: a T-junction.
// The rasterizer snaps each corner to its own sub-pixel, so the corner leaves the edge and a
// crack opens along it, through which a hidden face or the background shows. Splits every
// edge, across all the batches, at the corners that lie on it, so that along any line where
// surfaces meet both sides have the same corners; a triangle with corners on its edges becomes
// a fan about its centroid, its attributes interpolated. Returns how many triangles were split.
// The batches must be in one space (world space, as placed).
size_t split_t_junctions(const std::vector<TriangleBatch*>& batches);

}  // namespace glint
