#include "film/tone_map.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "core/error.h"

namespace glint {

float srgb_encode(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

namespace {

float tone_map_channel(float v, ToneMap tone_map) {
    switch (tone_map) {
        case ToneMap::kClamp:
            return v;
        case ToneMap::kReinhard:
            return v / (1.0f + v);
        case ToneMap::kAces:  // Narkowicz's fit of the ACES filmic curve
            return (v * (2.51f * v + 0.03f)) / (v * (2.43f * v + 0.59f) + 0.14f);
    }
    return v;
}

// floor(v·255 + ½ + offset), clamped; offset is the dither's, in levels. In double: in float
// the product rounds, and 0.7 (0.69999999) would land on 178.5 and give 179, not GL's 178.
uint8_t quantize(float v, float offset = 0.0f) {
    const double level = double(v) * 255.0 + 0.5 + double(offset);
    if (!(level > 0.0)) return 0;  // also NaN
    return uint8_t(std::min(255.0, level));
}

float dither_offset(bool dither, size_t pixel, int width) {
    if (!dither) return 0.0f;
    static const int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    int x = int(pixel % size_t(width)), y = int(pixel / size_t(width));
    return (float(kBayer[y & 3][x & 3]) + 0.5f) / 16.0f - 0.5f;
}

// A radiance channel as to_display_rgb8 shows it: exposed, tone mapped, then encoded.
float tone_mapped(float v, float scale, ToneMap tone_map) {
    return tone_map_channel(std::max(0.0f, v * scale), tone_map);
}
uint8_t encoded_byte(float t, float offset = 0.0f) { return quantize(srgb_encode(t), offset); }
uint8_t radiance_byte(float v, float scale, ToneMap tone_map, float offset = 0.0f) {
    return encoded_byte(tone_mapped(v, scale, tone_map), offset);
}

}  // namespace

DisplayEncoder::DisplayEncoder(float exposure, ToneMap tone_map)
    : exposure_(exposure), scale_(std::exp2(exposure)), tone_map_(tone_map) {
    // Byte k starts at the smallest tone-mapped t in [0, 1] that reaches it, by bisection over
    // the bit patterns, which order non-negative floats as their values.
    const auto byte_of = [](uint32_t bits) { return encoded_byte(std::bit_cast<float>(bits)); };
    const uint32_t one = std::bit_cast<uint32_t>(1.0f);
    starts_[0] = -INFINITY;
    for (int k = 1; k <= 256; ++k) {
        if (k == 256 || byte_of(one) < k) {
            starts_[k] = INFINITY;
            continue;
        }
        uint32_t lo = 0, hi = one;  // byte_of(hi) >= k
        while (lo < hi) {
            const uint32_t mid = lo + (hi - lo) / 2;
            if (byte_of(mid) >= k)
                hi = mid;
            else
                lo = mid + 1;
        }
        starts_[k] = std::bit_cast<float>(lo);
    }
    first_.resize((one >> 16) + 1);
    for (uint32_t top = 0; top <= (one >> 16); ++top) first_[top] = byte_of(top << 16);
    for (int k = 1; k < 256 && starts_[k + 1] < INFINITY; ++k)
        if (std::bit_cast<uint32_t>(starts_[k]) >> 16 ==
            std::bit_cast<uint32_t>(starts_[k + 1]) >> 16)
            throw std::logic_error(
                "DisplayEncoder: two bytes start among floats of the same top bits");
}

namespace {

// DisplayEncoder::byte with the tone map known when compiling, for the loop over a frame.
template <ToneMap kToneMap>
uint8_t encoder_byte(float v, float scale, const uint8_t* first, const float* starts) {
    const float t = tone_mapped(v, scale, kToneMap);
    // The sRGB encoding clamps; NaN (an infinity through Reinhard's curve) gives 0 there too:
    // selects, not a branch to the slow path.
    const float in_range = t >= 0.0f ? std::min(t, 1.0f) : 0.0f;
    // The table's byte is that of the smallest float sharing t's top bits: raise it past the
    // start t may have reached. A byte spans more than such a run of floats (0.9 % of its value
    // at 1, more below; the constructor checks), so there is at most one: no loop, no branch.
    const int k = first[std::bit_cast<uint32_t>(in_range) >> 16];
    return uint8_t(k + int(in_range >= starts[k + 1]));
}

}  // namespace

uint8_t DisplayEncoder::byte(float v) const {
    switch (tone_map_) {
        case ToneMap::kClamp:
            return encoder_byte<ToneMap::kClamp>(v, scale_, first_.data(), starts_);
        case ToneMap::kReinhard:
            return encoder_byte<ToneMap::kReinhard>(v, scale_, first_.data(), starts_);
        case ToneMap::kAces:
            return encoder_byte<ToneMap::kAces>(v, scale_, first_.data(), starts_);
    }
    return 0;
}

void DisplayEncoder::encode(const Image& image, std::vector<uint8_t>& out) const {
    if (image.content != ImageContent::kRadiance) {
        out = to_display_rgb8(image, exposure_, tone_map_);
        return;
    }
    static_assert(sizeof(Color) == 3 * sizeof(float));
    out.resize(image.pixels.size() * 3);
    const float* in = &image.pixels.data()->x;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, out.size(), 1 << 15),
                      [&](const tbb::blocked_range<size_t>& r) {
                          encode_radiance(in + r.begin(), r.size(), out.data() + r.begin());
                      });
}

namespace {

// A frame's channels to bytes. Arguments by value, the bytes written restrict-qualified: as far
// as the compiler knew, they could alias the encoder's members, which it then reloaded for
// every channel.
template <ToneMap kToneMap>
void encode_channels(const float* in, size_t count, uint8_t* __restrict out, float scale,
                     const uint8_t* first, const float* starts) {
    for (size_t i = 0; i < count; ++i) out[i] = encoder_byte<kToneMap>(in[i], scale, first, starts);
}

}  // namespace

void DisplayEncoder::encode_radiance(const float* in, size_t count, uint8_t* out) const {
    switch (tone_map_) {
        case ToneMap::kClamp:
            return encode_channels<ToneMap::kClamp>(in, count, out, scale_, first_.data(), starts_);
        case ToneMap::kReinhard:
            return encode_channels<ToneMap::kReinhard>(in, count, out, scale_, first_.data(),
                                                       starts_);
        case ToneMap::kAces:
            return encode_channels<ToneMap::kAces>(in, count, out, scale_, first_.data(), starts_);
    }
}

std::vector<uint8_t> to_linear_rgb8(const Image& image, bool dither) {
    std::vector<uint8_t> out(image.pixels.size() * 3);
    for (size_t i = 0; i < image.pixels.size(); ++i)
        for (int ch = 0; ch < 3; ++ch)
            out[3 * i + ch] = quantize(std::clamp(image.pixels[i][ch], 0.0f, 1.0f),
                                       dither_offset(dither, i, image.width));
    return out;
}

std::vector<uint8_t> to_display_rgb8(const Image& image, float exposure, ToneMap tone_map,
                                     bool dither) {
    std::vector<uint8_t> out(image.pixels.size() * 3);
    float depth_scale = 1.0f;
    if (image.content == ImageContent::kDepth) {
        float max_depth = 0.0f;
        for (const Color& c : image.pixels)
            if (std::isfinite(c.x)) max_depth = std::max(max_depth, c.x);
        depth_scale = max_depth > 0.0f ? 1.0f / max_depth : 1.0f;
    }
    const float scale = std::exp2(exposure);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        // A normal image holds zero where no surface was hit: show it black, not mid-grey.
        bool missed_normal = image.content == ImageContent::kNormal &&
                             glm::dot(image.pixels[i], image.pixels[i]) < 1e-12f;
        for (int ch = 0; ch < 3; ++ch) {
            float v = image.pixels[i][ch];
            switch (image.content) {
                case ImageContent::kRadiance:
                    out[3 * i + ch] =
                        radiance_byte(v, scale, tone_map, dither_offset(dither, i, image.width));
                    continue;
                case ImageContent::kNormal:
                    v = missed_normal ? 0.0f : 0.5f * (v + 1.0f);
                    break;
                case ImageContent::kDepth:
                    v = v * depth_scale;
                    break;
            }
            out[3 * i + ch] = quantize(v, dither_offset(dither, i, image.width));
        }
    }
    return out;
}

}  // namespace glint
