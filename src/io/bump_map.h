#pragma once

#include "scene/texture.h"

namespace glint {

// The tangent-space normal map of a height map (an MTL `bump`): at each texel the slopes of the
// height across and up the image, by central differences between the neighbouring texels
// (wrapping as the texture's sampler does), times `strength` (`-bm`), give the normal
// (−strength·∂h/∂x, −strength·∂h/∂y, 1), normalised and stored as `norm` maps and glTF's are:
// (n + 1)/2, x to the right, y up the image. The height is the texel's channel `channel` as
// `-imfchan` names it: 'r', 'g' or 'b', 'm' (the matte: alpha), else the luminance.
Texture normal_map_from_heights(const Texture& heights, char channel, float strength);

}  // namespace glint
