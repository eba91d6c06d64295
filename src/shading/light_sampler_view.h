#pragma once

#include <cmath>
#include <cstdint>

#include "core/frame.h"
#include "core/math.h"
#include "scene/light.h"
#include "shading/area_lights.h"
#include "shading/environment_view.h"
#include "shading/light_sample.h"
#include "shading/sampling.h"
#include "shading/sphere_lights.h"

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

enum class LightKind : uint8_t { kTriangle, kSphere, kPunctual, kBackground };

struct LightEntry {
    LightKind kind;
    uint32_t index;  // into the emissive triangles, the emissive spheres or the scene's lights
};

// A point on the disk of radius r about `center` perpendicular to unit `axis`.
GLINT_HD inline Vec3 light_disk_point(Vec3 center, Vec3 axis, float r, Vec2 u) {
    Frame frame = Frame::from_z(axis);
    Vec2 d = r * sample_concentric_disk(u);
    return center + d.x * frame.x + d.y * frame.y;
}

// The light sampler's tables as plain data (pointers into arrays LightSampler owns), with the
// queries the integrators make: what the CPU runs and a GPU will run, one source.
struct LightSamplerView {
    const LightEntry* entries = nullptr;
    const float* cdf = nullptr;  // normalised, cdf[count - 1] == 1
    const float* probability = nullptr;
    int count = 0;
    // The area lights alone (triangles and spheres), by power, for the classic integrators
    // (which light by the punctual lights themselves).
    const LightEntry* area_entries = nullptr;
    const float* area_cdf = nullptr;
    const float* area_probability = nullptr;
    int area_count = 0;
    // Emissive spheres, their chance in the main table, and which sphere an instance is (−1).
    const EmissiveSphere* spheres = nullptr;
    const float* sphere_selection = nullptr;
    const int32_t* sphere_of_instance = nullptr;
    uint32_t instance_count = 0;
    const EmissiveTriangle* emitters = nullptr;
    const TextureView* textures = nullptr;  // the scene's, for textured emitters
    const Light* lights = nullptr;
    EnvironmentView environment;
    double total_power = 0.0;
    Vec3 center{0.0f};
    float radius = 1.0f;  // of a sphere around every finite object

    GLINT_HD bool empty() const { return count == 0; }

    // The first entry whose cumulative share exceeds u (the last for u ≥ 1).
    GLINT_HD static int pick_in(const float* cdf_of, const float* probability_of, int n, float u,
                                float& selection) {
        int lo = 0, hi = n;
        while (lo < hi) {
            int mid = lo + (hi - lo) / 2;
            if (u < cdf_of[mid])
                hi = mid;
            else
                lo = mid + 1;
        }
        int i = lo < n - 1 ? lo : n - 1;
        selection = probability_of[i];
        return i;
    }
    GLINT_HD int pick(float u, float& selection) const {
        return pick_in(cdf, probability, count, u, selection);
    }

    // A point of emissive triangle t, chosen with probability `selection`, seen from p.
    GLINT_HD bool triangle_arrival(const EmissiveTriangle& t, float selection, Vec3 p, Vec2 u,
                                   LightArrival& out) const {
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
        out.radiance = emitted_radiance(t, textures, u.x, u.y);
        out.pdf = selection / t.area * distance2 / cos_light;
        out.area = true;
        return std::isfinite(out.pdf);
    }

    // A point of emissive sphere s, chosen with probability `selection`, seen from p.
    GLINT_HD bool sphere_arrival(const EmissiveSphere& sphere, float selection, Vec3 p, Vec2 u,
                                 LightArrival& out) const {
        Vec3 normal;
        float area_density;
        const Vec3 q = sphere.sample(u, normal, area_density);
        Vec3 d = q - p;
        float distance2 = glm::dot(d, d);
        if (!(distance2 > 0.0f) || !(area_density > 0.0f)) return false;
        out.distance = std::sqrt(distance2);
        out.wi = d / out.distance;
        float cos_light = -glm::dot(normal, out.wi);
        out.light_normal = cos_light >= 0.0f ? normal : -normal;
        if (sphere.two_sided) cos_light = std::fabs(cos_light);
        if (!(cos_light > 0.0f)) return false;
        out.point = q;
        out.radiance = sphere.radiance;
        out.pdf = selection * area_density * distance2 / cos_light;
        out.area = true;
        return std::isfinite(out.pdf);
    }

    // A point on an area light (triangle or sphere) chosen by power among the area lights.
    GLINT_HD bool sample_area_arrival(Vec3 p, float u_select, Vec2 u, LightArrival& out) const {
        if (area_count == 0) return false;
        float selection;
        const LightEntry& e =
            area_entries[pick_in(area_cdf, area_probability, area_count, u_select, selection)];
        out = LightArrival{};
        if (e.kind == LightKind::kSphere)
            return sphere_arrival(spheres[e.index], selection, p, u, out);
        return triangle_arrival(emitters[e.index], selection, p, u, out);
    }

    // The solid-angle density with which sample_arrival picks point q of the emissive sphere
    // instance `instance`, seen from p (0 when it is not one).
    GLINT_HD float sphere_pdf(uint32_t instance, Vec3 q, Vec3 p, float cos_light) const {
        if (instance >= instance_count || sphere_of_instance[instance] < 0 || !(cos_light > 0.0f))
            return 0.0f;
        const int32_t i = sphere_of_instance[instance];
        Vec3 d = q - p;
        return sphere_selection[i] * spheres[i].area_pdf_at(q) * glm::dot(d, d) / cos_light;
    }

    GLINT_HD bool sample_arrival(Vec3 p, float u_select, Vec2 u, LightArrival& out) const {
        if (empty()) return false;
        float selection;
        const LightEntry& e = entries[pick(u_select, selection)];
        out = LightArrival{};
        switch (e.kind) {
            case LightKind::kTriangle:
                return triangle_arrival(emitters[e.index], selection, p, u, out);
            case LightKind::kSphere:
                return sphere_arrival(spheres[e.index], selection, p, u, out);
            case LightKind::kPunctual: {
                LightSample s = sample_light(lights[e.index], p);
                if (max_component(s.intensity) <= 0.0f) return false;
                out.wi = s.to_light;
                out.distance = s.distance;
                out.radiance = kPi * s.intensity;
                out.pdf = selection;
                out.delta = true;
                return true;
            }
            case LightKind::kBackground:
                if (!environment.sample_next_event(u, out.wi, out.radiance, out.pdf)) return false;
                out.distance = kInfinity;
                out.pdf *= selection;
                return true;
        }
        return false;
    }

    // The solid-angle density with which sample_arrival picks a point of an emissive triangle
    // with radiance `radiance` seen from p at distance `distance` and cosine `cos_light`. Every
    // triangle of one radiance has the same area density, so the triangle itself is not needed.
    GLINT_HD float area_pdf(Color radiance, bool two_sided, float distance, float cos_light) const {
        if (empty() || !(cos_light > 0.0f)) return 0.0f;
        double area_density = luminance(radiance) * kPi * (two_sided ? 2.0 : 1.0) / total_power;
        return float(area_density * double(distance) * double(distance) / double(cos_light));
    }

    // The solid-angle density with which sample_arrival picks the environment along unit `wi`.
    GLINT_HD float environment_pdf(Vec3 wi) const {
        if (empty() || entries[count - 1].kind != LightKind::kBackground) return 0.0f;
        return probability[count - 1] * environment.next_event_pdf(wi);
    }

    // A cosine-distributed direction about out.normal, from either side of a two-sided emitter
    // (each half the time, the normal flipped for the back); the number of sides.
    GLINT_HD static float emit_from_a_side(bool two_sided, Vec2 u_direction, LightEmission& out) {
        float sides = 1.0f;
        if (two_sided) {
            sides = 2.0f;
            if (u_direction.x < 0.5f) {
                out.normal = -out.normal;
                u_direction.x *= 2.0f;
            } else {
                u_direction.x = 2.0f * u_direction.x - 1.0f;
            }
        }
        out.direction = Frame::from_z(out.normal).to_world(sample_cosine_hemisphere(u_direction));
        return sides;
    }

    GLINT_HD bool sample_emission(float u_select, Vec2 u_position, Vec2 u_direction,
                                  LightEmission& out) const {
        if (empty()) return false;
        float selection;
        const LightEntry& e = entries[pick(u_select, selection)];
        out = LightEmission{};
        switch (e.kind) {
            case LightKind::kTriangle: {
                const EmissiveTriangle& t = emitters[e.index];
                out.origin = triangle_point(t, u_position.x, u_position.y);
                out.normal = t.normal;
                const float sides = emit_from_a_side(t.two_sided, u_direction, out);
                const Color radiance = emitted_radiance(t, textures, u_position.x, u_position.y);
                out.weight = radiance * (kPi * t.area * sides / selection);
                out.area_radiance = radiance;
                out.area_pdf = selection / t.area;
                return true;
            }
            case LightKind::kSphere: {
                const EmissiveSphere& sphere = spheres[e.index];
                float area_density;
                out.origin = sphere.sample(u_position, out.normal, area_density);
                if (!(area_density > 0.0f)) return false;
                const float sides = emit_from_a_side(sphere.two_sided, u_direction, out);
                out.weight = sphere.radiance * (kPi * sides / (area_density * selection));
                out.area_radiance = sphere.radiance;
                out.area_pdf = selection * area_density;
                return true;
            }
            case LightKind::kPunctual: {
                const Light& light = lights[e.index];
                Color intensity = kPi * light.intensity * light.color;
                if (light.type == LightType::kDirectional) {
                    Vec3 w = glm::normalize(light.direction);
                    out.origin = light_disk_point(center - radius * w, w, radius, u_position);
                    out.direction = w;
                    out.weight = intensity * (kPi * radius * radius / selection);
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
            case LightKind::kBackground: {
                Vec3 towards;
                Color radiance;
                float pdf;
                if (!environment.sample(u_direction, towards, radiance, pdf)) return false;
                const Vec3 w = -towards;
                out.origin = light_disk_point(center - radius * w, w, radius, u_position);
                out.direction = w;
                out.weight = radiance * (kPi * radius * radius / (pdf * selection));
                return max_component(radiance) > 0.0f;
            }
        }
        return false;
    }
};

}  // namespace glint
