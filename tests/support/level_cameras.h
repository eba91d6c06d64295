#pragma once

#include <nlohmann/json.hpp>

#include "core/rng.h"
#include "scene/scene.h"

namespace glint::test {

// Cameras that the culling tests did not choose, in a generated level
// (visibility/level_generator.h), of every region of it (kind % kLevelCameraKinds):
//   0 inside a room, looking anywhere;
//   1 in a doorway, on its plane, and 2 just off it;
//   3 outdoors all around the building, looking at it;
//   4 behind the block of outdoor buildings, looking through them at it;
//   5 above the building, looking down at it;
//   6 below the ground, looking anywhere;
//   7 anywhere outdoors, looking anywhere.
// No eye is inside (or within a few centimetres of) an object: inside solid geometry nothing
// is defined to be seen. The near plane is 1 cm, the far plane 1 km.
inline constexpr int kLevelCameraKinds = 8;
Camera random_level_camera(const Scene& scene, Rng& rng, int kind);

// The same camera in the level scaled by `scale` about the origin and then moved by `offset`:
// its eye and clip planes follow, its orientation stays.
Camera placed_camera(const Camera& camera, float scale, Vec3 offset);

// A generated level's JSON scaled and moved the same way (objects, camera, path, zones,
// portals, anti-portals, fog distances).
nlohmann::ordered_json placed_level(nlohmann::ordered_json level, float scale, Vec3 offset);

}  // namespace glint::test
