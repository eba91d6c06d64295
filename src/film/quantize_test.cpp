#include <gtest/gtest.h>

#include <cmath>

#include "film/tone_map.h"

// Bytes round like GL's fixed-function conversion, floor(v·255 + ½) evaluated exactly: issue
// 15 found float arithmetic turning 0.7 (0.69999999 as a float) into 179, where Mesa gives 178.

namespace glint {
namespace {

uint8_t linear_byte(float v) {
    Image image(1, 1);
    image.pixels[0] = Color(v);
    return to_linear_rgb8(image)[0];
}

TEST(Quantize, RoundsTheFloatItIsGivenNotARoundedProduct) {
    EXPECT_EQ(linear_byte(0.7f), 178);
    EXPECT_EQ(linear_byte(0.5f), 128);
    EXPECT_EQ(linear_byte(std::nextafter(0.5f, 0.0f)), 127);
    // Every byte's own value, and its half-way points' float neighbours, land where exact
    // rounding puts them.
    for (int k = 0; k <= 255; ++k) {
        const float exact = float(k) / 255.0f;
        EXPECT_EQ(linear_byte(exact), k);
        if (k == 255) continue;
        const double half = (double(k) + 0.5) / 255.0;
        const float below = std::nextafter(float(half), 0.0f),
                    above = std::nextafter(float(half), 1.0f);
        EXPECT_EQ(linear_byte(below), double(below) < half ? k : k + 1) << k;
        EXPECT_EQ(linear_byte(above), double(above) < half ? k : k + 1) << k;
    }
}

}  // namespace
}  // namespace glint
