#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"

namespace glint {

// Splits a simple planar polygon (convex or concave, counter-clockwise about `normal`) into
// triangles by ear clipping; returns indices into `vertices`, three per triangle. A degenerate
// or self-intersecting polygon still yields n − 2 triangles (it falls back to a fan), so a
// bad face never makes a mesh lose vertices.
std::vector<uint32_t> triangulate_polygon(const std::vector<Vec3>& vertices, Vec3 normal);

// Newell's normal of a polygon: unit, following its winding; zero for a degenerate polygon.
Vec3 polygon_normal(const std::vector<Vec3>& vertices);

}  // namespace glint
