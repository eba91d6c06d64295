#pragma once

#include <cstdint>

#include "core/named_values.h"

namespace glint {

// The rasterizer's built-in shaders (builtin_shaders.h).
enum class RasterShading { kPhong, kGouraud, kUnlit, kAmbient, kNormals, kDepth, kUv, kAo };

inline constexpr NamedValue<RasterShading> kRasterShadingNames[] = {
    {"phong", RasterShading::kPhong},     {"gouraud", RasterShading::kGouraud},
    {"unlit", RasterShading::kUnlit},     {"ambient", RasterShading::kAmbient},
    {"normals", RasterShading::kNormals}, {"depth", RasterShading::kDepth},
    {"uv", RasterShading::kUv},           {"ao", RasterShading::kAo}};

// Which triangle owns a pixel centre exactly on an edge (both rules give each such pixel of a
// shared edge to exactly one of the triangles): Direct3D's top-left rule, or the rule Mesa's
// llvmpipe follows in an OpenGL window, left and bottom edges.
enum class FillRule : uint8_t { kTopLeft, kBottomLeft };

inline constexpr NamedValue<FillRule> kFillRuleNames[] = {{"d3d", FillRule::kTopLeft},
                                                          {"gl", FillRule::kBottomLeft}};

// Shadows of the punctual lights from shadow maps (shadow_maps.h): none, one texel's test
// (hard, as the ray tracer's shadow rays give), or percentage-closer filtering over 3 × 3
// bilinear taps (edges softened over about three texels).
enum class ShadowFilter : uint8_t { kOff, kHard, kPcf };

inline constexpr NamedValue<ShadowFilter> kShadowFilterNames[] = {
    {"off", ShadowFilter::kOff}, {"hard", ShadowFilter::kHard}, {"pcf", ShadowFilter::kPcf}};

// How lit (phong) frames are shaded: forward, each pixel lit as its triangle is drawn, or
// deferred, the surfaces first written to a G-buffer and then lit in one pass, each screen tile
// with only the lights whose range reaches it (deferred_lighting.h).
enum class RasterPipeline : uint8_t { kForward, kDeferred };

inline constexpr NamedValue<RasterPipeline> kRasterPipelineNames[] = {
    {"forward", RasterPipeline::kForward}, {"deferred", RasterPipeline::kDeferred}};

struct RasterSettings {
    int width = 640;  // pixels
    int height = 480;
    // The fixed-function specular: true takes the view vector from each point to the eye
    // (Direct3D 9's default, and what the ray tracer always does); false takes the camera's
    // backward axis everywhere, OpenGL's default infinite viewer (GL_LIGHT_MODEL_LOCAL_VIEWER
    // false).
    bool local_viewer = true;
    FillRule fill_rule = FillRule::kTopLeft;
    ShadowFilter shadows = ShadowFilter::kOff;
    int shadow_map_size = 2048;  // texels on a side of every map
    float ao_radius = 0.0f;      // the ao shading's reach; 0: ambient_occlusion_radius's
    int msaa = 1;                // samples per pixel of coverage and depth (msaa.h)
    RasterPipeline pipeline = RasterPipeline::kForward;
};

}  // namespace glint
