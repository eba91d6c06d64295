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

// to_display_rgb8 for every frame of a real-time loop (the viewer's), the same bytes: a
// radiance channel is exposed and tone mapped as there, but the sRGB power and quantisation
// that follow — a monotone map of [0, 1] to bytes — become a lookup by the value's top 16 bits
// and a comparison or two with the starts of the bytes (found once, by bisection). Rows run
// in parallel. Built for one exposure and tone map.
class DisplayEncoder {
  public:
    DisplayEncoder(float exposure, ToneMap tone_map);
    void encode(const Image& image, std::vector<uint8_t>& out) const;
    // `count` radiance floats (channels) to as many bytes, on the calling thread: for a renderer
    // that encodes its tiles while they are in cache.
    void encode_radiance(const float* in, size_t count, uint8_t* out) const;

  private:
    uint8_t byte(float v) const;

    float exposure_, scale_;
    ToneMap tone_map_;
    float starts_[257];           // the smallest tone-mapped value giving byte k; +∞: none
    std::vector<uint8_t> first_;  // per top 16 bits of a value in [0, 1]: its smallest's byte
};

// Clamped linear values quantised as floor(v·255 + ½): what a fixed-function OpenGL program
// writes to an 8-bit framebuffer, for comparisons against the GL equations.
std::vector<uint8_t> to_linear_rgb8(const Image& image, bool dither = false);

}  // namespace glint
