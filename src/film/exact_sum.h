#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>

#include "core/math.h"

namespace glint {

// A sum of floats that is the same in any order: each value is rounded once to a fixed-point
// grid of 2⁻⁶⁴ and the grid values add as 128-bit integers, exactly. A render split over threads,
// parts or machines, summed in whatever order its shares come back, is bit for bit the render
// made in one go (pbrt and Cycles fix the order instead, which a dynamic farm cannot).
//
// Range: a value's magnitude is capped at 2⁴⁰ (10¹²; radiance beyond it is a bug, not light),
// so 2²² such values still add without overflow; NaN counts as 0. Values below 2⁻⁶⁴ (5·10⁻²⁰)
// are lost, far below what a float image shows.
__extension__ typedef __int128 FixedPoint;

inline constexpr int kFixedFractionBits = 64;
inline constexpr float kFixedMagnitudeCap = 1099511627776.0f;  // 2⁴⁰

inline FixedPoint to_fixed(float value) {
    if (!(value == value)) return 0;  // NaN
    value = std::clamp(value, -kFixedMagnitudeCap, kFixedMagnitudeCap);
    const uint32_t bits = std::bit_cast<uint32_t>(value);
    const int biased = int((bits >> 23) & 0xFFu);
    FixedPoint mantissa = FixedPoint(bits & 0x7FFFFFu);
    if (biased != 0) mantissa |= FixedPoint(1) << 23;
    // value = mantissa · 2^(max(biased, 1) − 150); on the grid: · 2^64.
    const int shift = std::max(biased, 1) - 150 + kFixedFractionBits;
    FixedPoint magnitude = shift >= 0 ? mantissa << shift : (shift > -24 ? mantissa >> -shift : 0);
    return (bits >> 31) ? -magnitude : magnitude;
}

inline double from_fixed(FixedPoint value) {
    return double(value) * 5.42101086242752217e-20;  // 2⁻⁶⁴, exact
}

struct FixedColor {
    FixedPoint r = 0, g = 0, b = 0;

    void add(Color c) {
        r += to_fixed(c.r);
        g += to_fixed(c.g);
        b += to_fixed(c.b);
    }
    void add(const FixedColor& o) {
        r += o.r;
        g += o.g;
        b += o.b;
    }
    // The sum times `scale`, rounded once to float per channel.
    Color scaled(double scale) const {
        return Color(float(from_fixed(r) * scale), float(from_fixed(g) * scale),
                     float(from_fixed(b) * scale));
    }
    bool operator==(const FixedColor&) const = default;
};

}  // namespace glint
