#pragma once

#include "shading/fog.h"

namespace glint {

// What a vertex carries for fog evaluated per vertex (the factor) or per fog coordinate (the
// distance), and what a pixel makes of the interpolated value.
//
// Varyings are interpolated perspective-correctly, which is right for the distances that are
// affine in world space (view depth) or close to it. The depth buffer's z is affine in screen
// space instead, so for Z fog a vertex carries its value times its clip w — homogeneous, so
// that clipping at the near plane interpolates it right even from a vertex behind the eye —
// and the pixel divides by its own w: the value interpolated in screen space.
//
// A linear fog factor is carried unclamped and clamped at the pixel: it is affine in its
// distance, so per-vertex linear fog of the view depth (W fog) and of the depth buffer's z is
// the per-pixel fog exactly — clamped at the vertices, a triangle from inside the fog's range
// to far beyond it would interpolate between the clamped ends instead.

// The clip-space w of world point p: the view depth, as `clip_from_world` gives it.
inline float fog_clip_w(const FogView& view, float x, float y, float z) {
    const Mat4& m = view.clip_from_world;
    return m[0][3] * x + m[1][3] * y + m[2][3] * z + m[3][3];
}

inline float carried_fog(const FogSettings& fog, const FogView& view, Vec3 p) {
    const bool linear = fog.mode == FogMode::kLinear && fog.end != fog.start;
    const float d = fog_distance(fog, view, p);
    if (fog.distance != FogDistance::kDeviceDepth) {
        if (fog.evaluation == FogEvaluation::kCoordinate) return d;
        return linear ? (fog.end - d) / (fog.end - fog.start) : fog_factor(fog, d);
    }
    const Vec4 clip = view.clip_from_world * Vec4(p, 1.0f);
    const float depth_times_w = clip.z * 0.5f + clip.w * 0.5f;
    if (fog.evaluation == FogEvaluation::kCoordinate) return depth_times_w;
    if (linear) return (fog.end * clip.w - depth_times_w) / (fog.end - fog.start);
    return fog_factor(fog, d) * clip.w;
}

// The carried value back at a pixel at world point (x, y, z): for Z fog, divided by the pixel's
// w.
inline float screen_fog(const FogSettings& fog, const FogView& view, float carried, float x,
                        float y, float z) {
    return fog.distance == FogDistance::kDeviceDepth ? carried / fog_clip_w(view, x, y, z)
                                                     : carried;
}

}  // namespace glint
