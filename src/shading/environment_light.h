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
    struct Table {
        std::vector<float> row_cdf, column_cdf, texel_probability;
        // weight(x, y): a texel's weight before sin θ.
        template <typename Weight>
        void build(int w, int h, Weight&& weight);
        TexelDistribution view() const {
            return {row_cdf.data(), column_cdf.data(), texel_probability.data()};
        }
    };
    Table power_, compensated_;
    double luminance_integral_ = 0.0;
    EnvironmentView view_;
};

}  // namespace glint
