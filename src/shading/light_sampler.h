#pragma once

#include <cstdint>
#include <vector>

#include "core/bounds.h"
#include "scene/scene.h"
#include "shading/area_lights.h"

namespace glint {

// A light seen from a point, for next-event estimation.
struct LightArrival {
    Vec3 wi{0.0f};            // unit, towards the light
    float distance = 0.0f;    // to the light's point; ∞ for directional lights and the background
    Vec3 point{0.0f};         // on the light (area lights), for the shadow ray's far end
    Vec3 light_normal{0.0f};  // area lights: the emitting side's normal at `point`
    Color radiance{0.0f};     // incident radiance (area, background) or its delta equivalent
    float pdf = 0.0f;         // solid angle, light selection included; delta lights: selection
    bool delta = false;
    bool area = false;
};

// A ray leaving a light, for light tracing: `weight` is the emitted flux it carries (radiance ×
// cosine over the densities of its origin and direction, selection included).
struct LightEmission {
    Vec3 origin{0.0f}, direction{0.0f};
    Vec3 normal{0.0f};  // area lights: the surface normal on the side the ray leaves
    Color weight{0.0f};
    // Point and spot lights: the classic attenuation replaces the inverse square law, so the
    // first hit at distance d is scaled by d²·attenuation(d) (and cut at the light's range).
    const Light* punctual = nullptr;
    // The origin as a path vertex before any direction is chosen, for connecting to the camera:
    // radiance leaving it towards ω is `area_radiance` over `area_pdf` (area lights only).
    Color area_radiance{0.0f};
    float area_pdf = 0.0f;
};

// Every light of the physically based integrators, chosen in proportion to its power: emissive
// triangles (sampled uniformly by area), point, spot and directional lights (DESIGN.md: a light
// of intensity I has radiant intensity π·I), and the background's constant radiance.
class LightSampler {
  public:
    LightSampler(const Scene& scene, const std::vector<EmissiveTriangle>& emitters);

    bool empty() const { return cdf_.empty(); }

    bool sample_arrival(Vec3 p, float u_select, Vec2 u, LightArrival& out) const;

    // The solid-angle density with which sample_arrival picks a point of an emissive triangle
    // with radiance `radiance` seen from p at distance `distance` and cosine `cos_light`. Every
    // triangle of one radiance has the same area density, so the triangle itself is not needed.
    float area_pdf(Color radiance, bool two_sided, float distance, float cos_light) const;
    float background_pdf() const;

    bool sample_emission(float u_select, Vec2 u_position, Vec2 u_direction,
                         LightEmission& out) const;

  private:
    enum class Kind : uint8_t { kTriangle, kPunctual, kBackground };
    struct Entry {
        Kind kind;
        uint32_t index;
    };
    int pick(float u, float& probability) const;

    const Scene& scene_;
    const std::vector<EmissiveTriangle>& emitters_;
    std::vector<Entry> entries_;
    std::vector<float> cdf_;  // normalised, cdf_.back() == 1
    std::vector<float> probability_;
    double total_power_ = 0.0;
    Vec3 center_{0.0f};
    float radius_ = 1.0f;  // of a sphere around every finite object
};

}  // namespace glint
