#include "shading/mip_texture.h"

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "shading/classic_shading.h"
#include "support/test_support.h"

namespace glint {
namespace {

Texture checker(int size) {
    Texture t;
    t.width = t.height = size;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) t.texels.push_back(Vec4(float((x + y) % 2)));
    return t;
}

TEST(MipTexture, LevelsHalveDownToOneTexelAndKeepTheAverage) {
    MipTexture mips(checker(64));
    ASSERT_EQ(mips.levels().size(), 7u);  // 64, 32, ..., 1
    EXPECT_EQ(mips.levels()[1].width, 32);
    EXPECT_FLOAT_EQ(mips.levels().back().texel(0, 0).x, 0.5f);
    for (const Texture& level : mips.levels()) {
        double sum = 0.0;
        for (const Vec4& t : level.texels) sum += t.x;
        EXPECT_NEAR(sum / double(level.texels.size()), 0.5, 1e-6);
    }
    Texture odd;
    odd.width = 5;
    odd.height = 3;
    odd.texels.assign(15, Vec4(1.0f));
    MipTexture odd_mips(odd);
    EXPECT_EQ(odd_mips.levels()[1].width, 2);
    EXPECT_EQ(odd_mips.levels()[1].height, 1);
    EXPECT_EQ(odd_mips.levels().size(), 3u);
}

TEST(MipTexture, TrilinearBlendsTheTwoNearestLevels) {
    Texture ramp;
    ramp.width = ramp.height = 4;
    for (int i = 0; i < 16; ++i) ramp.texels.push_back(Vec4(float(i % 4) / 3.0f));
    MipTexture mips(ramp);
    Vec2 uv(0.3f, 0.6f);
    EXPECT_EQ(mips.sample(uv, 0.0f), sample_texture(mips.levels()[0], uv));
    EXPECT_EQ(mips.sample(uv, -2.0f), sample_texture(mips.levels()[0], uv));
    Vec4 a = sample_texture(mips.levels()[1], uv), b = sample_texture(mips.levels()[2], uv);
    Vec4 mid = mips.sample(uv, 1.25f);
    EXPECT_NEAR(mid.x, 0.75f * a.x + 0.25f * b.x, 1e-6f);
    EXPECT_EQ(mips.sample(uv, 50.0f), sample_texture(mips.levels().back(), uv));
}

TEST(MipTexture, LevelOfDetailIsLog2OfTexelsPerPixel) {
    // Moving 1/128 of the texture per pixel across a 256-texel texture: 2 texels per pixel.
    EXPECT_NEAR(mip_lod(Vec2(1.0f / 128.0f, 0.0f), Vec2(0.0f, 1.0f / 512.0f), 256, 256), 1.0f,
                1e-6f);
    EXPECT_NEAR(mip_lod(Vec2(0.0f), Vec2(0.0f, 8.0f / 256.0f), 256, 256), 3.0f, 1e-6f);
    EXPECT_EQ(mip_lod(Vec2(0.0f), Vec2(0.0f), 256, 256), 0.0f);
}

// A floor with a one-texel checkerboard, seen towards the horizon: far away many texels fall
// into each pixel, and the mipmapped lookup averages them to grey instead of aliasing.
TEST(RasterTextures, MipmapsTurnAFineCheckerboardGreyInTheDistance) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 64, "height": 64, "integrator": "raster", "shading": "unlit"},
        "camera": {"eye": [0, 1, 0], "look_at": [0, 0.6, -10], "fov": 40, "near": 0.05, "far": 500},
        "materials": {"checker": {"base_color": [1, 1, 1]}},
        "objects": [{"type": "polygon", "material": "checker",
                     "vertices": [[-100, 0, 0], [100, 0, 0], [100, 0, -200], [-100, 0, -200]]}]})");
    scene.textures.push_back(checker(256));
    scene.materials.back().base_color_map.texture = 0;
    // uv = (x, −z) in object units; scale so the 256 checks repeat every 2 units.
    scene.materials.back().base_color_map.uv_transform = Mat3(0.5f, 0, 0, 0, 0.5f, 0, 0, 0, 1);
    Image image = render(scene, 1, nullptr);
    // The far rows, just below the horizon.
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (int y = 30; y < 36; ++y)
        for (int x = 0; x < 64; ++x) {
            double v = image.at(x, y).x;
            sum += v;
            sum2 += v * v;
            ++n;
        }
    double mean = sum / n, variance = sum2 / n - mean * mean;
    EXPECT_NEAR(mean, 0.5, 0.05);
    EXPECT_LT(std::sqrt(std::max(0.0, variance)), 0.05);
}

}  // namespace
}  // namespace glint
