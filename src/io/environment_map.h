#pragma once

#include <string>

#include "core/diagnostics.h"
#include "scene/scene.h"
#include "scene/texture.h"

namespace glint {

// Reads an equirectangular environment map of linear radiance: Radiance RGBE (.hdr), OpenEXR
// (.exr) or PFM (.pfm). Throws InputError naming the file for anything else, for a map of
// non-finite or negative values, or one too small or too large to sample (1×1 to 16384×8192).
// Warns once when the map is not twice as wide as it is high (it is stretched to fit).
Texture read_environment_map(const std::string& path, Diagnostics& diagnostics);

// Lights `scene` by the map at `path` (its texture appended to scene.textures).
void set_environment_map(Scene& scene, const std::string& path, float intensity,
                         float rotation_degrees, Diagnostics& diagnostics);

}  // namespace glint
