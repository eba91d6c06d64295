#pragma once

#include <memory>
#include <string>

#include "app/commands.h"
#include "io/image_io.h"
#include "raster/raster_renderer.h"
#include "render/render_settings.h"
#include "scene/scene.h"
#include "visibility/culler.h"

namespace glint {

// `glint walk`'s frames: the level, its renderer and culler, and frame f's camera along the
// path; every process of a farm builds its own and renders the frames it is given.
class LevelWalk {
  public:
    explicit LevelWalk(const WalkArgs& args);  // loads and checks everything the flags name
    // The renderer and the culler hold the scene by reference: never copied, never moved.
    LevelWalk(const LevelWalk&) = delete;
    LevelWalk& operator=(const LevelWalk&) = delete;

    int frames() const { return frames_; }
    // Frame f culled (its statistics to `stats`) and, with `image`, drawn.
    void render(int frame, CullStats& stats, Image* image);
    // The file frame f is written to (an output pattern was given).
    std::string frame_path(int frame) const;
    const ImageWriteOptions& write_options() const { return write_; }
    int width() const { return settings_.width; }
    int height() const { return settings_.height; }

  private:
    Scene scene_;
    RenderSettings settings_;
    int frames_ = 0;
    CullLevel cull_ = CullLevel::kAll;
    std::string pattern_;
    ImageWriteOptions write_;
    std::unique_ptr<RasterRenderer> renderer_;
    std::unique_ptr<VisibilityCuller> culler_;
};

// One line of `glint walk`'s per-frame report.
std::string frame_report(int frame, const CullStats& stats);

}  // namespace glint
