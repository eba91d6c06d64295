#include "render/raster_view.h"

#include <algorithm>

#include "core/sobol.h"
#include "visibility/debug_views.h"

namespace glint {

namespace {

// Debug views of normals and depth keep one sample through the centre: a mean of normals or
// depths across an edge is neither surface's. Nor is multisampling's resolve what ambient
// occlusion is made from (the frame's normals and depth).
bool averages_samples(RasterShading shading) {
    return shading != RasterShading::kNormals && shading != RasterShading::kDepth;
}

// Samples of coverage per pixel: one for the views above, and for deferred shading, whose
// G-buffer keeps one surface per pixel.
int coverage_samples(const RenderSettings& settings) {
    const bool one_sample = !averages_samples(settings.shading) ||
                            settings.shading == RasterShading::kAo ||
                            (settings.pipeline == RasterPipeline::kDeferred &&
                             settings.shading == RasterShading::kPhong);
    return one_sample ? 1 : settings.msaa;
}

RasterSettings raster_settings(const RenderSettings& settings) {
    RasterSettings raster = settings.raster();
    raster.msaa = coverage_samples(settings);
    return raster;
}

}  // namespace

RasterView::RasterView(const Scene& scene, const RenderSettings& settings)
    : scene_(scene),
      renderer_(scene, raster_settings(settings)),
      culler_(scene, renderer_.triangle_counts()) {}

int supersampled_frames(const RenderSettings& settings) {
    return averages_samples(settings.shading) ? std::max(1, settings.samples_per_pixel) : 1;
}

Vec2 supersample_offset(int frame, int frames) {
    // Sobol points shifted by half a stratum, so that their mean is the pixel's centre (the
    // only point of one frame).
    if (frames <= 1) return Vec2(0.0f);
    const Vec2 u(float(sobol_dimension0(uint32_t(frame))) * 0x1p-32f,
                 float(sobol_dimension1(uint32_t(frame))) * 0x1p-32f);
    return glm::fract(u + Vec2(0.5f / float(frames))) - Vec2(0.5f);
}

const Image& RasterView::draw(const Camera& camera, const RenderSettings& settings,
                              CullStats& stats, DisplayOutput* display, Vec2 subpixel) {
    renderer_.resize(settings.width, settings.height, coverage_samples(settings));
    const float aspect = float(settings.width) / float(settings.height);
    // The culler's portal, occluder and fog stages reason from an eye point.
    const CullLevel level = camera.projection == Projection::kPerspective
                                ? settings.cull
                                : std::min(settings.cull, CullLevel::kFrustum);
    const std::vector<uint8_t>& draw = culler_.cull(camera, aspect, level, &stats);
    if (settings.level_overlay) {
        frame_ = renderer_.render(camera, settings.shading, &draw, nullptr, subpixel);
        draw_level_overlay(frame_, camera, scene_.level, culler_);
        return frame_;
    }
    return renderer_.render(camera, settings.shading, &draw, display, subpixel);
}

Image RasterView::map(const Camera& camera, float aspect, int size) const {
    return level_map(scene_.level, camera, aspect, culler_, size);
}

void render_raster_view(const RenderRequest& request, PartialFilm& film, RenderStatus& status) {
    const RenderSettings& settings = request.settings;
    RasterView view(request.scene, settings);
    CullStats stats;
    const int samples = supersampled_frames(settings);
    Image image;
    for (int i = 0; i < samples; ++i) {
        const Image& frame = view.draw(request.scene.camera, settings, stats, nullptr,
                                       supersample_offset(i, samples));
        if (i == 0) {
            image = frame;
            continue;
        }
        for (size_t p = 0; p < image.pixels.size(); ++p) image.pixels[p] += frame.pixels[p];
    }
    if (samples > 1)
        for (Color& c : image.pixels) c /= float(samples);
    status.cull = stats;
    if (settings.level_map)
        status.level_map =
            view.map(request.scene.camera, float(settings.width) / float(settings.height), 1024);
    if (request.progress) request.progress->finish();
    for (uint32_t band : request.shares.shares()) film.add_band(band, image);
}

}  // namespace glint
