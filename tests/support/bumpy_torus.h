#pragma once

#include "scene/mesh.h"

namespace glint {

// A closed, bumpy torus for tests and benchmarks: the grid (i, j), i < nu, j < nv, maps to
//   u = 2π·i/nu, v = 2π·j/nv, r(u, v) = 0.35·(1 + 0.15·sin(8u)·sin(6v)),
//   p(u, v) = ((1 + r·cos v)·cos u, r·sin v, (1 + r·cos v)·sin u),
// each grid cell split into two triangles: 2·nu·nv triangles, every edge shared by two.
TriangleMesh make_bumpy_torus(int nu, int nv);

}  // namespace glint
