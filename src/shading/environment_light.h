#pragma once

#include <vector>

#include "scene/scene.h"
#include "shading/environment_view.h"

namespace glint {

// The scene's environment made ready for rendering: the sampling tables of its map, built once.
// The queries are EnvironmentView's; the scene must outlive it (the view reads its map).
class EnvironmentLight {
  public:
    explicit EnvironmentLight(const Scene& scene);
    EnvironmentLight(const EnvironmentLight&) = delete;
    EnvironmentLight& operator=(const EnvironmentLight&) = delete;

    const EnvironmentView& view() const { return view_; }
    Color radiance(Vec3 direction) const { return view_.radiance(direction); }
    // ∫ luminance(L(ω)) dω over the sphere.
    double luminance_integral() const { return luminance_integral_; }

  private:
    std::vector<float> row_cdf_, column_cdf_, texel_probability_;
    double luminance_integral_ = 0.0;
    EnvironmentView view_;
};

}  // namespace glint
