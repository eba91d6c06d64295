#pragma once

#include <memory>
#include <optional>

#include "accel/accelerator.h"
#include "film/partial_film.h"
#include "render/raster_view.h"
#include "render/render_settings.h"

namespace glint {

// What one live frame shows and what it took.
struct LiveFrame {
    const Image* image = nullptr;   // valid until the next frame
    std::optional<CullStats> cull;  // raster
    uint32_t passes = 0;    // progressive methods: passes (raster: supersampled frames) so far
    bool converged = true;  // all settings.samples_per_pixel passes are in
};

// Frames of one scene from a camera that moves, for the interactive viewer: what does not depend
// on the camera — the rasterizer's placed triangles and the culler's zones (RasterView), the
// ray accelerator — is built once, on first use. A progressive method adds one pass per frame
// to the passes before it until restart(), up to settings.samples_per_pixel; the film adds up
// exactly, so n passes are the image of `glint render --spp n` bit for bit, as every other
// method's frame is that of `glint render`; a supersampled raster view likewise adds one frame
// of its pattern at a time. Ray methods see scene.camera (the caller moves
// it); the scene must outlive the view.
class LiveView {
  public:
    explicit LiveView(const Scene& scene) : scene_(scene) {}

    // With `display`, a raster frame's display bytes too, made as it is drawn, where it can be.
    LiveFrame frame(const RenderSettings& settings, DisplayOutput* display = nullptr);
    // Progressive methods start over (the camera or what the image depends on changed).
    void restart() {
        film_.reset();
        raster_frames_ = 0;
    }
    // The rasterizer's prepared triangles are rebuilt (the fog's vertex tessellation changed).
    void rebuild_raster() { raster_.reset(); }
    const RasterView* raster() const { return raster_.get(); }
    const Accelerator& accelerator(AcceleratorKind kind);

  private:
    LiveFrame raster_frame(const RenderSettings& settings, DisplayOutput* display);

    const Scene& scene_;
    std::unique_ptr<RasterView> raster_;
    std::unique_ptr<Accelerator> accelerator_;
    AcceleratorKind accelerator_kind_ = AcceleratorKind::kEmbree;
    std::optional<PartialFilm> film_;
    Image image_;
    // Supersampled raster: the sum of the frames drawn since restart(), their count and the
    // last one's culling.
    Image raster_sum_;
    int raster_frames_ = 0;
    CullStats raster_stats_;
};

}  // namespace glint
