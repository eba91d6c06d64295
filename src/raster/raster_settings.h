#pragma once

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

struct RasterSettings {
    int width = 640;  // pixels
    int height = 480;
    // The fixed-function specular: true takes the view vector from each point to the eye
    // (Direct3D 9's default, and what the ray tracer always does); false takes the camera's
    // backward axis everywhere, OpenGL's default infinite viewer (GL_LIGHT_MODEL_LOCAL_VIEWER
    // false).
    bool local_viewer = true;
};

}  // namespace glint
