#pragma once

#include <utility>

#include "raster/raster_renderer.h"
#include "support/test_support.h"
#include "visibility/culler.h"

namespace glint::test {

// A scene rasterized with a culler in front: the same frame at any culling level, to compare.
struct CulledFrames {
    SceneJob scene;
    RasterRenderer renderer;
    VisibilityCuller culler;

    explicit CulledFrames(SceneJob s)
        : scene(std::move(s)),
          renderer(scene, scene.settings.raster()),
          culler(scene, renderer.triangle_counts()) {}

    float aspect() const { return float(scene.settings.width) / float(scene.settings.height); }

    Image frame(const Camera& camera, CullLevel level, CullStats* stats = nullptr) {
        const auto& draw = culler.cull(camera, aspect(), level, stats);
        return renderer.render(camera, RasterShading::kPhong, &draw);
    }

    // Pixels where culling at `level` changes the frame.
    size_t pixels_changed(const Camera& camera, CullLevel level) {
        const Image culled = frame(camera, level), drawn = frame(camera, CullLevel::kNone);
        size_t changed = 0;
        for (size_t p = 0; p < culled.pixels.size(); ++p)
            changed += culled.pixels[p] != drawn.pixels[p];
        return changed;
    }
};

}  // namespace glint::test
