#pragma once

#include "core/math.h"
#include "core/named_values.h"

namespace glint {

enum class FogMode { kNone, kLinear, kExp, kExp2 };

// What "distance" means for fog.
enum class FogDistance {
    kDeviceDepth,  // the depth buffer's z in [0, 1] (Direct3D 9 pixel Z-fog): start/end in that
                   // range
    kViewDepth,    // distance along the view axis (W-fog; OpenGL's eye-plane distance)
    kRange,        // true distance from the eye (range fog)
    kPlane,        // distance from a given plane
};

// Where the rasterizer evaluates fog.
enum class FogEvaluation {
    kVertex,      // fog factor per vertex, interpolated (Direct3D vertex fog)
    kCoordinate,  // distance per vertex, interpolated; factor per pixel (OpenGL's fog coordinate)
    kPixel,       // exact distance and factor per pixel (table fog)
};

inline constexpr NamedValue<FogEvaluation> kFogEvaluationNames[] = {
    {"vertex", FogEvaluation::kVertex},
    {"coordinate", FogEvaluation::kCoordinate},
    {"pixel", FogEvaluation::kPixel}};

// One layer of exponential height fog: density·e^(−falloff·(h − height)).
struct HeightFogLayer {
    float density = 0.0f;
    float falloff = 1.0f;
    float height = 0.0f;
};

// Exponential height fog after Unreal's: up to two layers integrated analytically along the view
// segment, starting `start_distance` from the eye, capped at `max_opacity`, not applied beyond
// `cutoff_distance` (0: everywhere), in the colour `inscattering`. On top of it, the light it
// scatters from the scene's first directional light: `directional_inscattering` ×
// max(0, view·(−light direction))^`directional_exponent` × the fogged share of the segment from
// `directional_start_distance`, not capped.
struct HeightFog {
    bool enabled = false;
    HeightFogLayer layers[2];
    int layer_count = 1;
    float start_distance = 0.0f;
    float max_opacity = 1.0f;
    float cutoff_distance = 0.0f;
    Color inscattering{0.5f, 0.6f, 0.7f};
    Color directional_inscattering{0.0f};
    float directional_exponent = 4.0f;
    float directional_start_distance = 0.0f;
};

struct FogSettings {
    FogMode mode = FogMode::kNone;
    FogDistance distance = FogDistance::kRange;
    FogEvaluation evaluation = FogEvaluation::kPixel;
    float start = 0.0f;  // linear fog, in scene units (depth-buffer units for kDeviceDepth)
    float end = 1.0f;
    float density = 1.0f;  // exp and exp² fog, per scene unit (per depth unit for kDeviceDepth)
    Vec4 plane{0.0f, 1.0f, 0.0f, 0.0f};  // kPlane: distance |n·p + w|, n unit
    Color color{0.5f, 0.5f, 0.5f};
    int vertex_tessellation = 0;  // per-vertex fog: split each triangle into 4^n before drawing
    // Per-vertex fog: split triangles by distance until the fog at every edge's midpoint is
    // within this of the per-pixel fog (0: not).
    float vertex_tolerance = 0.0f;
    HeightFog height;
    bool apply_to_background = false;

    bool enabled() const { return mode != FogMode::kNone || height.enabled; }
};

}  // namespace glint
