#include "shading/light_sampler.h"

#include <algorithm>

namespace glint {

namespace {

float spot_solid_angle(const Light& light) {
    return 2.0f * kPi * (1.0f - std::cos(0.5f * (light.inner_cone + light.outer_cone)));
}

}  // namespace

LightSampler::LightSampler(const Scene& scene, const std::vector<EmissiveTriangle>& emitters,
                           const EnvironmentLight& environment) {
    LightSamplerView& v = view_;
    Bounds3 bounds = scene.finite_bounds();
    if (!bounds.empty()) {
        v.center = 0.5f * (bounds.min + bounds.max);
        v.radius = std::max(1e-3f, 0.5f * glm::length(bounds.max - bounds.min));
    }
    std::vector<double> power;
    auto add = [&](LightKind kind, uint32_t index, double p) {
        if (!(p > 0.0)) return;
        entries_.push_back({kind, index});
        power.push_back(p);
    };
    for (uint32_t i = 0; i < emitters.size(); ++i) {
        const EmissiveTriangle& t = emitters[i];
        add(LightKind::kTriangle, i,
            luminance(t.radiance) * t.area * kPi * (t.two_sided ? 2.0 : 1.0));
    }
    const double area = kPi * double(v.radius) * double(v.radius);
    for (uint32_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        double intensity = kPi * l.intensity * luminance(l.color);
        switch (l.type) {
            case LightType::kPoint:
                add(LightKind::kPunctual, i, 4.0 * kPi * intensity);
                break;
            case LightType::kSpot:
                add(LightKind::kPunctual, i, spot_solid_angle(l) * intensity);
                break;
            case LightType::kDirectional:
                add(LightKind::kPunctual, i, intensity * area);
                break;
        }
    }
    add(LightKind::kBackground, 0, area * environment.luminance_integral());
    for (double p : power) v.total_power += p;
    double running = 0.0;
    for (double p : power) {
        running += p;
        cdf_.push_back(float(running / v.total_power));
        probability_.push_back(float(p / v.total_power));
    }
    if (!cdf_.empty()) cdf_.back() = 1.0f;
    v.entries = entries_.data();
    v.cdf = cdf_.data();
    v.probability = probability_.data();
    v.count = int(cdf_.size());
    double triangle_power = 0.0;
    for (const EmissiveTriangle& t : emitters)
        triangle_power += luminance(t.radiance) * t.area * (t.two_sided ? 2.0 : 1.0);
    double running_triangles = 0.0;
    for (const EmissiveTriangle& t : emitters) {
        const double p = luminance(t.radiance) * t.area * (t.two_sided ? 2.0 : 1.0);
        running_triangles += p;
        triangle_cdf_.push_back(
            float(triangle_power > 0.0 ? running_triangles / triangle_power : 1.0));
        triangle_probability_.push_back(float(triangle_power > 0.0 ? p / triangle_power : 0.0));
    }
    if (!triangle_cdf_.empty() && triangle_power > 0.0) {
        triangle_cdf_.back() = 1.0f;
        v.triangle_cdf = triangle_cdf_.data();
        v.triangle_probability = triangle_probability_.data();
        v.triangle_count = int(triangle_cdf_.size());
    }
    v.emitters = emitters.data();
    for (const Texture& t : scene.textures) textures_.push_back(t.view());
    v.textures = textures_.data();
    v.lights = scene.lights.data();
    v.environment = environment.view();
}

}  // namespace glint
