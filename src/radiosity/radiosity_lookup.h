#pragma once

#include "accel/hit.h"
#include "core/math.h"
#include "radiosity/patch_mesh.h"
#include "radiosity/radiosity_solver.h"

namespace glint {

// The radiance leaving the patch mesh at a ray's hit on it (the hit of a ray traced against
// patch_scene(mesh)): the corner radiances of the patch on the side the ray came from,
// interpolated barycentrically — the ray tracer's first-hit lookup of the solution.
Color radiosity_at(const PatchMesh& mesh, const RadiositySolution& solution, const Hit& hit);

}  // namespace glint
