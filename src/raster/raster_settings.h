#pragma once

#include <cstdint>

#include "core/named_values.h"

namespace glint {

// The rasterizer's built-in shaders (builtin_shaders.h).
enum class RasterShading { kPhong, kGouraud, kUnlit, kAmbient, kNormals, kDepth, kUv };

inline constexpr NamedValue<RasterShading> kRasterShadingNames[] = {
    {"phong", RasterShading::kPhong},
    {"gouraud", RasterShading::kGouraud},
    {"unlit", RasterShading::kUnlit},
    {"ambient", RasterShading::kAmbient},
    {"normals", RasterShading::kNormals},
    {"depth", RasterShading::kDepth},
    {"uv", RasterShading::kUv}};

// Which triangle owns a pixel centre exactly on an edge (both rules give each such pixel of a
// shared edge to exactly one of the triangles): Direct3D's top-left rule, or the rule Mesa's
// llvmpipe follows in an OpenGL window, left and bottom edges.
enum class FillRule : uint8_t { kTopLeft, kBottomLeft };

inline constexpr NamedValue<FillRule> kFillRuleNames[] = {{"d3d", FillRule::kTopLeft},
                                                          {"gl", FillRule::kBottomLeft}};

struct RasterSettings {
    int width = 640;  // pixels
    int height = 480;
    // The fixed-function specular: true takes the view vector from each point to the eye
    // (Direct3D 9's default, and what the ray tracer always does); false takes the camera's
    // backward axis everywhere, OpenGL's default infinite viewer (GL_LIGHT_MODEL_LOCAL_VIEWER
    // false).
    bool local_viewer = true;
    FillRule fill_rule = FillRule::kTopLeft;
};

}  // namespace glint
