#pragma once

#include <string>

#include "film/image.h"
#include "scene/scene.h"

namespace glint {

enum class RasterShading { kPhong, kGouraud, kUnlit, kAmbient, kNormals, kDepth, kUv };

// "phong" (per-pixel lighting), "gouraud" (per-vertex), "unlit", "ambient", "normals", "depth",
// "uv"; throws InputError naming `place` for anything else.
RasterShading parse_raster_shading(const std::string& name, const std::string& file = "",
                                   const std::string& place = "--shading");

// Draws every instance of the scene with the software rasterizer: one draw call per instance
// and material, unlit materials with the unlit shader, one-sided materials back-face culled.
// No shadows, reflections or area-light illumination (emissive surfaces show their emission).
Image render_raster(const Scene& scene, RasterShading shading);

}  // namespace glint
