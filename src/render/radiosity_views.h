#pragma once

#include <string>

#include "accel/accelerator.h"
#include "film/image.h"
#include "radiosity/patch_mesh.h"
#include "radiosity/radiosity_solver.h"
#include "scene/scene.h"

namespace glint {

enum class RadiosityView { kRaster, kRaycast };

RadiosityView parse_radiosity_view(const std::string& name, const std::string& file = "",
                                   const std::string& place = "--radiosity-view");

// The radiosity solution from the scene's camera — the views that combine the solver with a
// display path, which is why they live above radiosity/, raster/ and trace/: drawn by the
// rasterizer, Gouraud-shaded from the corner radiances (one sample per pixel), or ray cast
// through the patch mesh with radiosity_at (settings.samples_per_pixel stratified rays per
// pixel). Both show the background where nothing is hit.
Image draw_radiosity(const Scene& scene, const PatchMesh& mesh, const RadiositySolution& solution);
Image raycast_radiosity(const Scene& scene, const PatchMesh& mesh,
                        const RadiositySolution& solution, const Accelerator& patches, int threads);

}  // namespace glint
