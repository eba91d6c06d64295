#pragma once

#include <cmath>

#include "core/vector_clones.h"
#include "raster/fragment_batch.h"
#include "raster/shadow_maps.h"
#include "raster/vertex_fog.h"
#include "scene/scene.h"
#include "shading/classic_shading.h"
#include "shading/fog_context.h"
#include "shading/light_sample.h"

namespace glint {

// The batched forms of the built-in shaders' arithmetic (fragment_batch.h): each lane does what
// the one-fragment function does, operation for operation.

// A lane's three floats starting at varying `first`.
struct BatchVec3 {
    const float* x;
    const float* y;
    const float* z;
    BatchVec3(const FragmentBatch& f, int first)
        : x(f.v[first]), y(f.v[first + 1]), z(f.v[first + 2]) {}
};

// A colour or direction as three plain floats.
struct Color3 {
    float c[3];
    explicit Color3(Vec3 v) : c{v.x, v.y, v.z} {}
};

// PhongShader's plain_lighting for every lane: normal at varying `normal` (normalised here),
// world position at `position`, vertex colour at `color`; `shadows` and `infinite_viewer` as
// ShaderUniforms has them. Lanes are computed in local arrays, which the compiler knows alias
// nothing.
GLINT_VECTOR_CLONES inline void plain_lighting_batch(const Material& m, const Scene& scene,
                                                     const ShadowMaps* shadows, Vec3 eye,
                                                     Vec3 infinite_viewer, const FragmentBatch& f,
                                                     int position, int normal, int color,
                                                     ColorBatch& out) {
    alignas(64) float n[3][kBatch], c[3][kBatch];
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < kBatch; ++i) {
            n[k][i] = f.v[normal + k][i];
            c[k][i] = f.v[color + k][i];
        }
    // −x, the back side's normal, is x · −1 exactly.
    const float side = f.front_facing ? 1.0f : -1.0f;
    for (int i = 0; i < kBatch; ++i) {
        const float len = std::sqrt(n[0][i] * n[0][i] + n[1][i] * n[1][i] + n[2][i] * n[2][i]);
        // The quotients are discarded where len is 0.
        const float x = n[0][i] / len, y = n[1][i] / len, z = n[2][i] / len;
        n[0][i] = (len > 0.0f ? x : n[0][i]) * side;
        n[1][i] = (len > 0.0f ? y : n[1][i]) * side;
        n[2][i] = (len > 0.0f ? z : n[2][i]) * side;
    }
    // The classic surface of the vertex colour, and the global ambient term. (Plain floats:
    // glm's operator[] is a switch, which keeps loops from being vectorized.)
    const Color3 material_ambient(m.ambient), material_diffuse(m.diffuse),
        global_ambient(scene.ambient_light);
    alignas(64) float ambient[3][kBatch], diffuse[3][kBatch], result[3][kBatch];
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < kBatch; ++i) {
            ambient[k][i] = material_ambient.c[k] * c[k][i];
            diffuse[k][i] = material_diffuse.c[k] * c[k][i];
            result[k][i] = ambient[k][i] * global_ambient.c[k];
        }
    const bool specular = m.shininess > 0.0f && max_component(m.specular) > 0.0f;
    for (size_t l = 0; l < scene.lights.size(); ++l) {
        const Light& light = scene.lights[l];
        // Every lane's sample of the light: one for all from a directional light (unshadowed).
        alignas(64) float to_light[3][kBatch], intensity[3][kBatch], light_ambient[3][kBatch],
            light_specular[3][kBatch];
        auto store = [&](const LightSample& sample, int i) {
            for (int k = 0; k < 3; ++k) {
                to_light[k][i] = Color3(sample.to_light).c[k];
                intensity[k][i] = Color3(sample.intensity).c[k];
                light_ambient[k][i] = Color3(sample.ambient).c[k];
                light_specular[k][i] = Color3(sample.specular).c[k];
            }
        };
        if (light.type == LightType::kDirectional && !shadows) {
            const LightSample everywhere = sample_light(light, Vec3(0.0f));
            for (int i = 0; i < kBatch; ++i) store(everywhere, i);
        } else {
            for (int i = 0; i < kBatch; ++i) {
                const Vec3 at(f.v[position][i], f.v[position + 1][i], f.v[position + 2][i]);
                LightSample sample = sample_light(light, at);
                cast_shadow(shadows, l, at, Vec3(n[0][i], n[1][i], n[2][i]), sample);
                store(sample, i);
            }
        }
        alignas(64) float n_dot_l[kBatch], term[3][kBatch];
        for (int i = 0; i < kBatch; ++i)
            n_dot_l[i] =
                n[0][i] * to_light[0][i] + n[1][i] * to_light[1][i] + n[2][i] * to_light[2][i];
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < kBatch; ++i) {
                const float unlit = ambient[k][i] * light_ambient[k][i];
                const float lit = unlit + diffuse[k][i] * intensity[k][i] * n_dot_l[i];
                term[k][i] = n_dot_l[i] <= 0.0f ? unlit : lit;
            }
        if (specular)
            for (int i = 0; i < f.count; ++i) {
                if (n_dot_l[i] <= 0.0f) continue;
                const Vec3 at(f.v[position][i], f.v[position + 1][i], f.v[position + 2][i]);
                const Vec3 to_eye =
                    infinite_viewer == Vec3(0.0f) ? glm::normalize(eye - at) : infinite_viewer;
                const Vec3 h =
                    glm::normalize(Vec3(to_light[0][i], to_light[1][i], to_light[2][i]) + to_eye);
                const Color s =
                    m.specular *
                    Color(light_specular[0][i], light_specular[1][i], light_specular[2][i]) *
                    std::pow(std::max(0.0f, glm::dot(Vec3(n[0][i], n[1][i], n[2][i]), h)),
                             m.shininess);
                for (int k = 0; k < 3; ++k) term[k][i] += s[k];
            }
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < kBatch; ++i) result[k][i] += term[k][i];
    }
    for (int i = 0; i < kBatch; ++i) {
        out.r[i] = m.emission.x + result[0][i];
        out.g[i] = m.emission.y + result[1][i];
        out.b[i] = m.emission.z + result[2][i];
    }
}

// fog_factor of each lane's distance; linear fog without a call per lane.
GLINT_VECTOR_CLONES inline void fog_factors(const FogSettings& fog, const float* distance,
                                            float* factor) {
    if (fog.mode != FogMode::kLinear) {
        for (int i = 0; i < kBatch; ++i) factor[i] = fog_factor(fog, distance[i]);
        return;
    }
    const float start = fog.start, end = fog.end;
    for (int i = 0; i < kBatch; ++i) {
        const float d = distance[i];
        const float ramp = end != start ? (end - d) / (end - start) : (d < end ? 1.0f : 0.0f);
        factor[i] = d == kInfinity ? 0.0f : glm::clamp(ramp, 0.0f, 1.0f);
    }
}

// FoggedShader's fog for every lane, over the colours `out` the inner shader gave: world
// position at varying `position`, the carried factor or distance after it.
GLINT_VECTOR_CLONES inline void fog_batch(const SceneFog& fog, const FragmentBatch& f, int position,
                                          ColorBatch& out) {
    const FogSettings& settings = *fog.context.settings;
    const BatchVec3 p(f, position);
    if (settings.mode != FogMode::kNone) {
        alignas(64) float carried[kBatch], factor[kBatch];
        if (settings.evaluation != FogEvaluation::kPixel)
            for (int i = 0; i < kBatch; ++i)
                carried[i] =
                    screen_fog(settings, fog.view, f.v[position + 3][i], p.x[i], p.y[i], p.z[i]);
        if (settings.evaluation == FogEvaluation::kVertex) {
            for (int i = 0; i < kBatch; ++i) factor[i] = glm::clamp(carried[i], 0.0f, 1.0f);
        } else if (settings.evaluation == FogEvaluation::kCoordinate) {
            fog_factors(settings, carried, factor);
        } else {
            alignas(64) float distance[kBatch];
            if (settings.distance == FogDistance::kRange) {
                const Vec3 eye = fog.view.eye;
                for (int i = 0; i < kBatch; ++i) {
                    const float dx = p.x[i] - eye.x, dy = p.y[i] - eye.y, dz = p.z[i] - eye.z;
                    distance[i] = std::sqrt(dx * dx + dy * dy + dz * dz);
                }
            } else {
                for (int i = 0; i < kBatch; ++i)
                    distance[i] = fog_distance(settings, fog.view, Vec3(p.x[i], p.y[i], p.z[i]));
            }
            fog_factors(settings, distance, factor);
        }
        const Color3 color(settings.color);
        for (int i = 0; i < kBatch; ++i) {
            out.r[i] = factor[i] * out.r[i] + (1.0f - factor[i]) * color.c[0];
            out.g[i] = factor[i] * out.g[i] + (1.0f - factor[i]) * color.c[1];
            out.b[i] = factor[i] * out.b[i] + (1.0f - factor[i]) * color.c[2];
        }
    }
    if (!settings.height.enabled) return;
    for (int i = 0; i < f.count; ++i) {
        const Vec3 to_point = Vec3(p.x[i], p.y[i], p.z[i]) - fog.view.eye;
        const float length = glm::length(to_point);
        if (!(length > 0.0f)) continue;
        const Color c = apply_height_fog(fog.context, Color(out.r[i], out.g[i], out.b[i]),
                                         fog.view.eye, to_point / length, length);
        out.r[i] = c.x;
        out.g[i] = c.y;
        out.b[i] = c.z;
    }
}

}  // namespace glint
