#pragma once

#include <cstdint>

#include "scene/scene.h"

namespace glint {

// A 64-bit hash (FNV-1a) of everything a physically based image depends on: geometry,
// materials, textures, lights, camera and the render settings except the sample count (a
// resumed render may ask for more samples than the one that wrote the checkpoint).
uint64_t scene_fingerprint(const Scene& scene);

}  // namespace glint
