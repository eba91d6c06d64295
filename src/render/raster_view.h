#pragma once

#include <vector>

#include "film/image.h"
#include "raster/raster_renderer.h"
#include "render/render_request.h"
#include "visibility/culler.h"

namespace glint {

// The rasterizer behind visibility culling, kept from frame to frame: `glint render`'s raster
// method draws one frame with it, the viewer every frame, so both give the same pixels for the
// same camera and settings. The scene must outlive it.
class RasterView {
  public:
    RasterView(const Scene& scene, const RenderSettings& settings);

    // The frame from `camera` at settings' size, shading and culling (with the level overlay
    // when settings ask for it); valid until the next call.
    // With `display`, the frame's display bytes too where they can be made as it is drawn (not
    // with the overlay, drawn over the finished frame).
    const Image& draw(const Camera& camera, const RenderSettings& settings, CullStats& stats,
                      DisplayOutput* display = nullptr, Vec2 subpixel = Vec2(0.0f));
    // The top-down map of the last frame's culling.
    Image map(const Camera& camera, float aspect, int size) const;
    const RasterRenderer& renderer() const { return renderer_; }

  private:
    const Scene& scene_;
    RasterRenderer renderer_;
    VisibilityCuller culler_;
    Image frame_;
};

// How many frames `raster` averages for settings' spp: one for the normals and depth views.
int supersampled_frames(const RenderSettings& settings);
// Where frame `frame` of `frames` samples its pixels, off their centres (in pixels, within ±½):
// a stratified (Sobol) pattern whose mean is the centre.
Vec2 supersample_offset(int frame, int frames);

// The method table's entry for `raster`: one RasterView frame from the scene's camera, with the
// culling's statistics and map; with spp > 1 a radiance frame is supersampled, the mean in
// linear light of spp frames each sampling its pixels at one point of a stratified (Sobol)
// pattern. The whole frame is drawn whatever bands are asked for (a frame takes milliseconds; a
// farm splits frame sequences instead).
void render_raster_view(const RenderRequest& request, PartialFilm& film, RenderStatus& status);

}  // namespace glint
