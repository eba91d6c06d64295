#pragma once

#include <tiny_gltf.h>

#include "core/math.h"

namespace glint {

// KHR_texture_transform as the matrix applied to (u, v, 1): uv' = T · R · S · uv. R turns the
// UVs counter-clockwise as the UV map is drawn, v down: u' = u cos r + v sin r,
// v' = −u sin r + v cos r. The extension's GLSL listing has the transpose (KhronosGroup/glTF
// issue 1563); implementations and the TextureTransformTest sample follow its text. Values that
// are missing or not numbers take their defaults; a transform that is not finite is none.
Mat3 gltf_texture_transform(const tinygltf::Value& extension);

}  // namespace glint
