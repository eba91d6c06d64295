#include "shading/light_sampler.h"

#include <algorithm>

#include "shading/light_sample.h"
#include "shading/sampling.h"

namespace glint {

namespace {

float spot_solid_angle(const Light& light) {
    return 2.0f * kPi * (1.0f - std::cos(0.5f * (light.inner_cone + light.outer_cone)));
}

// A point on the disk of radius r about `center` perpendicular to unit `axis`.
Vec3 disk_point(Vec3 center, Vec3 axis, float r, Vec2 u) {
    Frame frame = Frame::from_z(axis);
    Vec2 d = r * sample_concentric_disk(u);
    return center + d.x * frame.x + d.y * frame.y;
}

}  // namespace

LightSampler::LightSampler(const Scene& scene, const std::vector<EmissiveTriangle>& emitters)
    : scene_(scene), emitters_(emitters) {
    Bounds3 bounds = scene.finite_bounds();
    if (!bounds.empty()) {
        center_ = 0.5f * (bounds.min + bounds.max);
        radius_ = std::max(1e-3f, 0.5f * glm::length(bounds.max - bounds.min));
    }
    std::vector<double> power;
    auto add = [&](Kind kind, uint32_t index, double p) {
        if (!(p > 0.0)) return;
        entries_.push_back({kind, index});
        power.push_back(p);
    };
    for (uint32_t i = 0; i < emitters.size(); ++i) {
        const EmissiveTriangle& t = emitters[i];
        add(Kind::kTriangle, i, luminance(t.radiance) * t.area * kPi * (t.two_sided ? 2.0 : 1.0));
    }
    const double area = kPi * double(radius_) * double(radius_);
    for (uint32_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        double intensity = kPi * l.intensity * luminance(l.color);
        switch (l.type) {
            case LightType::kPoint:
                add(Kind::kPunctual, i, 4.0 * kPi * intensity);
                break;
            case LightType::kSpot:
                add(Kind::kPunctual, i, spot_solid_angle(l) * intensity);
                break;
            case LightType::kDirectional:
                add(Kind::kPunctual, i, intensity * area);
                break;
        }
    }
    add(Kind::kBackground, 0, 4.0 * kPi * area * luminance(scene.background));
    for (double p : power) total_power_ += p;
    double running = 0.0;
    for (double p : power) {
        running += p;
        cdf_.push_back(float(running / total_power_));
        probability_.push_back(float(p / total_power_));
    }
    if (!cdf_.empty()) cdf_.back() = 1.0f;
}

int LightSampler::pick(float u, float& probability) const {
    int i = int(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin());
    i = std::min(i, int(cdf_.size()) - 1);
    probability = probability_[size_t(i)];
    return i;
}

bool LightSampler::sample_arrival(Vec3 p, float u_select, Vec2 u, LightArrival& out) const {
    if (empty()) return false;
    float selection;
    const Entry& e = entries_[size_t(pick(u_select, selection))];
    out = LightArrival{};
    switch (e.kind) {
        case Kind::kTriangle: {
            const EmissiveTriangle& t = emitters_[e.index];
            Vec3 q = triangle_point(t, u.x, u.y);
            Vec3 d = q - p;
            float distance2 = glm::dot(d, d);
            if (!(distance2 > 0.0f)) return false;
            out.distance = std::sqrt(distance2);
            out.wi = d / out.distance;
            float cos_light = -glm::dot(t.normal, out.wi);
            out.light_normal = cos_light >= 0.0f ? t.normal : -t.normal;
            if (t.two_sided) cos_light = std::fabs(cos_light);
            if (!(cos_light > 0.0f)) return false;
            out.point = q;
            out.radiance = t.radiance;
            out.pdf = selection / t.area * distance2 / cos_light;
            out.area = true;
            return std::isfinite(out.pdf);
        }
        case Kind::kPunctual: {
            LightSample s = sample_light(scene_.lights[e.index], p);
            if (max_component(s.intensity) <= 0.0f) return false;
            out.wi = s.to_light;
            out.distance = s.distance;
            out.radiance = kPi * s.intensity;
            out.pdf = selection;
            out.delta = true;
            return true;
        }
        case Kind::kBackground:
            out.wi = sample_uniform_sphere(u);
            out.distance = kInfinity;
            out.radiance = scene_.background;
            out.pdf = selection * kUniformSpherePdf;
            return true;
    }
    return false;
}

float LightSampler::area_pdf(Color radiance, bool two_sided, float distance,
                             float cos_light) const {
    if (empty() || !(cos_light > 0.0f)) return 0.0f;
    double area_density = luminance(radiance) * kPi * (two_sided ? 2.0 : 1.0) / total_power_;
    return float(area_density * double(distance) * double(distance) / double(cos_light));
}

float LightSampler::background_pdf() const {
    if (empty() || entries_.back().kind != Kind::kBackground) return 0.0f;
    return probability_.back() * kUniformSpherePdf;
}

bool LightSampler::sample_emission(float u_select, Vec2 u_position, Vec2 u_direction,
                                   LightEmission& out) const {
    if (empty()) return false;
    float selection;
    const Entry& e = entries_[size_t(pick(u_select, selection))];
    out = LightEmission{};
    switch (e.kind) {
        case Kind::kTriangle: {
            const EmissiveTriangle& t = emitters_[e.index];
            out.origin = triangle_point(t, u_position.x, u_position.y);
            out.normal = t.normal;
            float sides = 1.0f;
            if (t.two_sided) {  // either side, each half the time
                sides = 2.0f;
                if (u_direction.x < 0.5f) {
                    out.normal = -t.normal;
                    u_direction.x *= 2.0f;
                } else {
                    u_direction.x = 2.0f * u_direction.x - 1.0f;
                }
            }
            out.direction =
                Frame::from_z(out.normal).to_world(sample_cosine_hemisphere(u_direction));
            out.weight = t.radiance * (kPi * t.area * sides / selection);
            out.area_radiance = t.radiance;
            out.area_pdf = selection / t.area;
            return true;
        }
        case Kind::kPunctual: {
            const Light& light = scene_.lights[e.index];
            Color intensity = kPi * light.intensity * light.color;
            if (light.type == LightType::kDirectional) {
                Vec3 w = glm::normalize(light.direction);
                out.origin = disk_point(center_ - radius_ * w, w, radius_, u_position);
                out.direction = w;
                out.weight = intensity * (kPi * radius_ * radius_ / selection);
                return true;
            }
            out.origin = light.position;
            out.direction = sample_uniform_sphere(u_direction);
            float falloff =
                light.type == LightType::kSpot ? spot_falloff(light, out.direction) : 1.0f;
            out.weight = intensity * (falloff / (kUniformSpherePdf * selection));
            out.punctual = &light;
            return falloff > 0.0f;
        }
        case Kind::kBackground: {
            Vec3 w = sample_uniform_sphere(u_direction);
            out.origin = disk_point(center_ - radius_ * w, w, radius_, u_position);
            out.direction = w;
            out.weight =
                scene_.background * (kPi * radius_ * radius_ / (kUniformSpherePdf * selection));
            return true;
        }
    }
    return false;
}

}  // namespace glint
