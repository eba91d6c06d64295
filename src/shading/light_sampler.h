#pragma once

#include <cstdint>
#include <vector>

#include "core/bounds.h"
#include "scene/scene.h"
#include "shading/area_lights.h"
#include "shading/environment_light.h"
#include "shading/light_sampler_view.h"
#include "shading/sphere_lights.h"

namespace glint {

// Every light of the physically based integrators, chosen in proportion to its power: emissive
// triangles and spheres (sampled uniformly by area), point, spot and directional lights (DESIGN.md:
// a light of intensity I has radiant intensity π·I), and the environment (by its power through a
// sphere round the scene). Builds the tables once; the queries are LightSamplerView's.
class LightSampler {
  public:
    LightSampler(const Scene& scene, const std::vector<EmissiveTriangle>& emitters,
                 const std::vector<EmissiveSphere>& spheres, const EnvironmentLight& environment);
    LightSampler(const LightSampler&) = delete;
    LightSampler& operator=(const LightSampler&) = delete;

    const LightSamplerView& view() const { return view_; }
    bool empty() const { return view_.empty(); }
    bool sample_arrival(Vec3 p, float u_select, Vec2 u, LightArrival& out) const {
        return view_.sample_arrival(p, u_select, u, out);
    }
    float area_pdf(Color radiance, bool two_sided, float distance, float cos_light) const {
        return view_.area_pdf(radiance, two_sided, distance, cos_light);
    }
    float environment_pdf(Vec3 wi) const { return view_.environment_pdf(wi); }
    bool sample_emission(float u_select, Vec2 u_position, Vec2 u_direction,
                         LightEmission& out) const {
        return view_.sample_emission(u_select, u_position, u_direction, out);
    }

  private:
    std::vector<LightEntry> entries_;
    std::vector<float> cdf_;
    std::vector<float> probability_;
    std::vector<TextureView> textures_;
    std::vector<LightEntry> area_entries_;
    std::vector<float> area_cdf_, area_probability_;
    std::vector<float> sphere_selection_;
    std::vector<int32_t> sphere_of_instance_;
    LightSamplerView view_;
};

}  // namespace glint
