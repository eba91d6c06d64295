#include "render/raster_view.h"

#include "visibility/debug_views.h"

namespace glint {

RasterView::RasterView(const Scene& scene, const RenderSettings& settings)
    : scene_(scene),
      renderer_(scene, settings.raster()),
      culler_(scene, renderer_.triangle_counts()) {}

const Image& RasterView::draw(const Camera& camera, const RenderSettings& settings,
                              CullStats& stats, DisplayOutput* display) {
    renderer_.resize(settings.width, settings.height);
    const float aspect = float(settings.width) / float(settings.height);
    // The culler's portal, occluder and fog stages reason from an eye point.
    const CullLevel level = camera.projection == Projection::kPerspective
                                ? settings.cull
                                : std::min(settings.cull, CullLevel::kFrustum);
    const std::vector<uint8_t>& draw = culler_.cull(camera, aspect, level, &stats);
    if (settings.level_overlay) {
        frame_ = renderer_.render(camera, settings.shading, &draw);
        draw_level_overlay(frame_, camera, scene_.level, culler_);
        return frame_;
    }
    return renderer_.render(camera, settings.shading, &draw, display);
}

Image RasterView::map(const Camera& camera, float aspect, int size) const {
    return level_map(scene_.level, camera, aspect, culler_, size);
}

void render_raster_view(const RenderRequest& request, PartialFilm& film, RenderStatus& status) {
    const RenderSettings& settings = request.settings;
    RasterView view(request.scene, settings);
    CullStats stats;
    const Image& image = view.draw(request.scene.camera, settings, stats);
    status.cull = stats;
    if (settings.level_map)
        status.level_map =
            view.map(request.scene.camera, float(settings.width) / float(settings.height), 1024);
    if (request.progress) request.progress->finish();
    for (uint32_t band : request.shares.shares()) film.add_band(band, image);
}

}  // namespace glint
