#pragma once

#include "accel/accelerator.h"
#include "film/image.h"
#include "radiosity/patch_mesh.h"
#include "radiosity/radiosity_solver.h"
#include "render/render_request.h"
#include "scene/scene.h"
#include "trace/trace_settings.h"

namespace glint {

// The method table's entry for `radiosity`: meshes the scene into patches, solves, and shows the
// solution by settings.radiosity_view. The solution is global: every part of a farm solves it
// (deterministically) and shows its bands.
void render_radiosity_view(const RenderRequest& request, PartialFilm& film, RenderStatus& status);

// The solution from the scene's camera — the views that combine the solver with a display path,
// which is why they live above radiosity/, raster/ and trace/: drawn by the rasterizer,
// Gouraud-shaded from the corner radiances (one sample per pixel), or ray cast through the patch
// mesh with radiosity_at (settings.samples_per_pixel stratified rays per pixel). Both show the
// background where nothing is hit.
Image draw_radiosity(const Scene& scene, int width, int height, const PatchMesh& mesh,
                     const RadiositySolution& solution);
Image raycast_radiosity(const Scene& scene, const TraceSettings& settings, const PatchMesh& mesh,
                        const RadiositySolution& solution, const Accelerator& patches);

}  // namespace glint
