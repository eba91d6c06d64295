#include "shading/light_sampler.h"

#include <algorithm>

namespace glint {

namespace {

float spot_solid_angle(const Light& light) {
    return 2.0f * kPi * (1.0f - std::cos(0.5f * (light.inner_cone + light.outer_cone)));
}

}  // namespace

LightSampler::LightSampler(const Scene& scene, const std::vector<EmissiveTriangle>& emitters,
                           const std::vector<EmissiveSphere>& spheres,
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
    for (uint32_t i = 0; i < spheres.size(); ++i) {
        const EmissiveSphere& e = spheres[i];
        add(LightKind::kSphere, i,
            luminance(e.radiance) * e.area * kPi * (e.two_sided ? 2.0 : 1.0));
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
    // The area lights' own table, and each sphere's chance in the main one.
    std::vector<double> area_power;
    for (size_t i = 0; i < entries_.size(); ++i)
        if (entries_[i].kind == LightKind::kTriangle || entries_[i].kind == LightKind::kSphere) {
            area_entries_.push_back(entries_[i]);
            area_power.push_back(power[i]);
        }
    double area_total = 0.0;
    for (double p : area_power) area_total += p;
    double area_running = 0.0;
    for (double p : area_power) {
        area_running += p;
        area_cdf_.push_back(float(area_running / area_total));
        area_probability_.push_back(float(p / area_total));
    }
    if (!area_cdf_.empty()) area_cdf_.back() = 1.0f;
    v.area_entries = area_entries_.data();
    v.area_cdf = area_cdf_.data();
    v.area_probability = area_probability_.data();
    v.area_count = int(area_cdf_.size());
    sphere_selection_.assign(spheres.size(), 0.0f);
    for (size_t i = 0; i < entries_.size(); ++i)
        if (entries_[i].kind == LightKind::kSphere)
            sphere_selection_[entries_[i].index] = probability_[i];
    sphere_of_instance_.assign(scene.instances.size(), -1);
    for (uint32_t i = 0; i < spheres.size(); ++i)
        sphere_of_instance_[spheres[i].instance] = int32_t(i);
    v.spheres = spheres.data();
    v.sphere_selection = sphere_selection_.data();
    v.sphere_of_instance = sphere_of_instance_.data();
    v.instance_count = uint32_t(scene.instances.size());
    v.emitters = emitters.data();
    for (const Texture& t : scene.textures) textures_.push_back(t.view());
    v.textures = textures_.data();
    v.lights = scene.lights.data();
    v.environment = environment.view();
}

}  // namespace glint
