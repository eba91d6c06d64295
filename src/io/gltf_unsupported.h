#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace glint {

// What a glTF document holds that glint reads past without using: one line per feature (the
// first material or primitive that has it named), so the loader warns once about each instead of
// dropping it silently. Material textures other than the base colour's (normal, occlusion,
// emissive), alpha modes, sampler wrap and magnification modes glint does not
// follow, vertex colours.
std::vector<std::string> unsupported_gltf_features(const tinygltf::Model& model);

}  // namespace glint
