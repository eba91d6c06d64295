#include "render/raster_view.h"

#include "raster/raster_renderer.h"
#include "visibility/culler.h"
#include "visibility/debug_views.h"

namespace glint {

void render_raster_view(const RenderRequest& request, PartialFilm& film, RenderStatus& status) {
    const Scene& scene = request.scene;
    const RenderSettings& settings = request.settings;
    RasterRenderer renderer(scene, settings.raster());
    VisibilityCuller culler(scene, renderer.triangle_counts());
    CullStats stats;
    const float aspect = float(settings.width) / float(settings.height);
    // The culler's portal, occluder and fog stages reason from an eye point.
    const CullLevel level = scene.camera.projection == Projection::kPerspective
                                ? settings.cull
                                : std::min(settings.cull, CullLevel::kFrustum);
    const std::vector<uint8_t>& draw = culler.cull(scene.camera, aspect, level, &stats);
    Image image = renderer.render(scene.camera, settings.shading, &draw);
    if (settings.level_overlay) draw_level_overlay(image, scene.camera, scene.level, culler);
    status.cull = stats;
    if (settings.level_map) status.level_map = level_map(scene.level, scene.camera, aspect, culler);
    if (request.progress) request.progress->finish();
    for (uint32_t band : request.shares.shares()) film.add_band(band, image);
}

}  // namespace glint
