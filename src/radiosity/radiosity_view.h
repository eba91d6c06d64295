#pragma once

#include <string>

#include "accel/accelerator.h"
#include "accel/hit.h"
#include "film/image.h"
#include "radiosity/patch_mesh.h"
#include "radiosity/radiosity_solver.h"
#include "scene/scene.h"

namespace glint {

enum class RadiosityView { kRaster, kRaycast };

RadiosityView parse_radiosity_view(const std::string& name, const std::string& file = "",
                                   const std::string& place = "--radiosity-view");

// The radiance leaving the patch mesh at a ray's hit on it (the hit of a ray traced against
// patch_scene(mesh)): the corner radiances of the patch on the side the ray came from,
// interpolated barycentrically — the ray tracer's first-hit lookup of the solution.
Color radiosity_at(const PatchMesh& mesh, const RadiositySolution& solution, const Hit& hit);

// The solution from the scene's camera: drawn by the rasterizer, Gouraud-shaded from the corner
// radiances (one sample per pixel), or ray cast through the patch mesh with radiosity_at
// (settings.samples_per_pixel stratified rays per pixel). Both show settings.background where
// nothing is hit.
Image draw_radiosity(const Scene& scene, const PatchMesh& mesh, const RadiositySolution& solution);
Image raycast_radiosity(const Scene& scene, const PatchMesh& mesh,
                        const RadiositySolution& solution, const Accelerator& patches, int threads);

}  // namespace glint
