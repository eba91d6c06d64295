#pragma once

#include <cstdint>

#include "scene/scene.h"

namespace glint {

// A 64-bit hash (FNV-1a) of everything in the scene a physically based image depends on:
// geometry, materials, textures, lights, background and camera. A checkpoint adds the settings.
uint64_t scene_fingerprint(const Scene& scene);

}  // namespace glint
