#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/named_values.h"
#include "film/image.h"

namespace glint {

enum class ToneMap { kClamp, kReinhard, kAces };

inline constexpr NamedValue<ToneMap> kToneMapNames[] = {
    {"clamp", ToneMap::kClamp}, {"reinhard", ToneMap::kReinhard}, {"aces", ToneMap::kAces}};

// The sRGB transfer function (IEC 61966-2-1) of a linear value in [0, 1].
float srgb_encode(float linear);
float srgb_decode(float encoded);

// 8-bit RGB for display: radiance is scaled by 2^exposure, tone mapped and sRGB-encoded;
// normal and depth images are mapped to [0, 1] as ImageContent describes, without sRGB.
// With `dither`, a 4 × 4 ordered (Bayer) offset of under half a level is added before
// quantising, which turns the banding of smooth gradients (fog) into fine, fixed noise.
std::vector<uint8_t> to_display_rgb8(const Image& image, float exposure, ToneMap tone_map,
                                     bool dither = false);

// Clamped linear values quantised as floor(v·255 + ½): what a fixed-function OpenGL program
// writes to an 8-bit framebuffer, for comparisons against the GL equations.
std::vector<uint8_t> to_linear_rgb8(const Image& image, bool dither = false);

}  // namespace glint
