#pragma once

#include "scene/mesh.h"

namespace glint {

// Fills mesh.tangents, one per vertex, from the texture coordinates of set `uv_set` (0: uvs,
// 1: uvs1), for normal mapping when a file gives none: each triangle's ∂p/∂u and ∂p/∂v
// (Lengyel's method) summed at its corners, the tangent made orthogonal to the vertex normal
// (or the summed face normal), and w = ±1 such that w·(n × t) points up the texture image,
// towards decreasing v (glTF's convention: v = 0 is the image's top row, a normal map's +y is
// up). Not MikkTSpace: the two agree where the uv mapping is smooth across triangles. Leaves the
// mesh without tangents when it has no such texture coordinates.
void compute_tangents(TriangleMesh& mesh, int uv_set);

}  // namespace glint
