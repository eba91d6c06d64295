#include <gtest/gtest.h>

#include <bit>
#include <random>

#include "film/tone_map.h"

namespace glint {
namespace {

// Every kind of float a frame can hold: a fine ramp over the displayed range (every byte
// boundary), random patterns (negative, huge, tiny, infinite, NaN) and the boundaries' exact
// neighbours.
Image awkward_values() {
    std::vector<float> values;
    for (int i = 0; i <= 200000; ++i) values.push_back(float(i) / 100000.0f);  // 0 .. 2
    std::mt19937 random(7);
    for (int i = 0; i < 300000; ++i) values.push_back(std::bit_cast<float>(uint32_t(random())));
    for (float v : {0.0f, -0.0f, 1.0f, 0.0031308f, INFINITY, -INFINITY, NAN, 1e-45f, 3e38f})
        for (float d : {-1.0f, 0.0f, 1.0f}) values.push_back(std::nextafter(v, d * INFINITY));
    Image image(int(values.size() / 3), 1);
    for (size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = Color(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
    return image;
}

TEST(DisplayEncoder, GivesTheBytesOfToDisplayRgb8) {
    const Image image = awkward_values();
    for (ToneMap tone_map : {ToneMap::kClamp, ToneMap::kReinhard, ToneMap::kAces})
        for (float exposure : {0.0f, -1.5f, 2.0f}) {
            std::vector<uint8_t> fast;
            DisplayEncoder(exposure, tone_map).encode(image, fast);
            const std::vector<uint8_t> exact = to_display_rgb8(image, exposure, tone_map);
            size_t differ = 0;
            for (size_t i = 0; i < exact.size(); ++i)
                if (fast[i] != exact[i] && differ++ < 3)
                    ADD_FAILURE() << name_of(kToneMapNames, tone_map) << " exposure " << exposure
                                  << ": " << (&image.pixels[0].x)[i] << " gives " << int(fast[i])
                                  << ", not " << int(exact[i]);
            EXPECT_EQ(differ, 0u);
        }
}

TEST(DisplayEncoder, ShowsNormalAndDepthImagesAsToDisplayRgb8Does) {
    Image normals = awkward_values();
    normals.content = ImageContent::kNormal;
    std::vector<uint8_t> fast;
    DisplayEncoder(0.0f, ToneMap::kClamp).encode(normals, fast);
    EXPECT_EQ(fast, to_display_rgb8(normals, 0.0f, ToneMap::kClamp));
}

}  // namespace
}  // namespace glint
