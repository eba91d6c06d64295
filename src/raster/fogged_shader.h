#pragma once

#include "raster/builtin_shaders.h"
#include "raster/vertex_fog.h"
#include "shading/fog_context.h"

namespace glint {

// The colour c of world point p fogged, `carried` the fog value interpolated from the vertices
// (carried_fog): the factor per vertex, the distance per vertex (factor per pixel;
// vertex_fog.h), or neither (both per pixel from p). Height fog is integrated per pixel along
// the eye segment in every mode.
inline Color fogged(const SceneFog& fog, Color c, Vec3 p, float carried) {
    const FogSettings& settings = *fog.context.settings;
    if (settings.mode != FogMode::kNone) {
        const float screen = screen_fog(settings, fog.view, carried, p.x, p.y, p.z);
        float f = settings.evaluation == FogEvaluation::kVertex ? glm::clamp(screen, 0.0f, 1.0f)
                  : settings.evaluation == FogEvaluation::kCoordinate
                      ? fog_factor(settings, screen)
                      : fog_factor(settings, fog_distance(settings, fog.view, p));
        c = blend_fog(c, f, settings.color);
    }
    if (!settings.height.enabled) return c;
    Vec3 to_point = p - fog.view.eye;
    float length = glm::length(to_point);
    return length > 0.0f ? apply_height_fog(fog.context, c, fog.view.eye, to_point / length, length)
                         : c;
}

// Adds the scene's fog to any built-in shader, evaluated where FogSettings::evaluation says:
// the factor per vertex (interpolated), the distance per vertex (interpolated, factor per
// pixel; vertex_fog.h), or both per pixel from the interpolated world position. Height fog is
// integrated per pixel along the eye segment in every mode.
template <Shader S>
struct FoggedShader {
    static constexpr int kVaryings =
        S::kVaryings + 4;  // + world position, + fog factor or distance
    static_assert(kVaryings <= kMaxVaryings);
    S inner;
    const SceneFog* fog;

    ClipVertex vertex(const VertexInput& in) const {
        ClipVertex out = inner.vertex(in);
        Vec3 p = inner.u.world_position(in);
        out.varyings.v[S::kVaryings + 0] = p.x;
        out.varyings.v[S::kVaryings + 1] = p.y;
        out.varyings.v[S::kVaryings + 2] = p.z;
        out.varyings.v[S::kVaryings + 3] = carried_fog(*fog->context.settings, fog->view, p);
        return out;
    }

    bool uses_derivatives() const { return glint::uses_derivatives(inner); }
    bool writes_depth() const { return glint::writes_depth(inner); }
    bool always_covers() const { return glint::always_covers(inner); }
    auto pixel(const Fragment& f) const {
        auto c = inner.pixel(f);
        if constexpr (std::same_as<decltype(c), Vec4>)
            return Vec4(fog_pixel(Color(c), f.varyings), c.w);
        else
            return fog_pixel(c, f.varyings);
    }

    bool shades_batches() const requires BatchShader<S> { return glint::shades_batches(inner); }
    // The inner shader's, the position, and the carried factor or distance where it is read.
    uint32_t batch_varyings() const requires BatchShader<S> {
        const bool carried = fog->context.settings->mode != FogMode::kNone &&
                             fog->context.settings->evaluation != FogEvaluation::kPixel;
        return inner.batch_varyings() | varying_bits(S::kVaryings, carried ? 4 : 3);
    }
    void pixels(const FragmentBatch& f, ColorBatch& out) const requires BatchShader<S> {
        inner.pixels(f, out);
        fog_batch(*fog, f, S::kVaryings, out);
    }

  private:
    Color fog_pixel(Color c, const Varyings& v) const {
        const float* p = v.v + S::kVaryings;
        return fogged(*fog, c, Vec3(p[0], p[1], p[2]), p[3]);
    }
};

}  // namespace glint
