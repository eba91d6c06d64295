#include "io/image_io.h"

#include <ImfArray.h>
#include <ImfRgbaFile.h>
#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "film/tone_map.h"
#include "support/test_support.h"

namespace glint {
namespace {

Image gradient() {
    Image image(5, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) image.at(x, y) = Color(0.25f * x, 0.5f * y, 3.0f);
    return image;
}

TEST(ImageIo, PfmRoundTripsExactly) {
    test::TempDir dir;
    std::string path = (dir.path() / "a.pfm").string();
    Image image = gradient();
    write_image(path, image, {});
    Image back = read_pfm(path);
    ASSERT_EQ(back.width, 5);
    ASSERT_EQ(back.height, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) EXPECT_EQ(back.at(x, y), image.at(x, y));
}

TEST(ImageIo, ExrHoldsLinearValuesTopRowFirst) {
    test::TempDir dir;
    for (bool half : {false, true}) {
        std::string path = (dir.path() / (half ? "h.exr" : "f.exr")).string();
        write_image(path, gradient(), ImageWriteOptions{0.0f, ToneMap::kClamp, half});
        Imf::RgbaInputFile file(path.c_str());
        Imath::Box2i dw = file.dataWindow();
        ASSERT_EQ(dw.max.x - dw.min.x + 1, 5);
        Imf::Array2D<Imf::Rgba> pixels(3, 5);
        file.setFrameBuffer(&pixels[0][0], 1, 5);
        file.readPixels(dw.min.y, dw.max.y);
        EXPECT_FLOAT_EQ(float(pixels[2][4].r), 1.0f);
        EXPECT_FLOAT_EQ(float(pixels[2][4].g), 1.0f);
        EXPECT_FLOAT_EQ(float(pixels[0][1].r), 0.25f);
        EXPECT_FLOAT_EQ(float(pixels[0][1].b), 3.0f);  // no clamping in linear output
    }
}

// Another writer's file: RGBA halves with a data window not at the origin, read back by glint.
TEST(ImageIo, ExrFromAnotherWriterReadsBack) {
    test::TempDir dir;
    std::string path = (dir.path() / "rgba.exr").string();
    {
        Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(4, 2)),
            data(Imath::V2i(10, 20), Imath::V2i(14, 22));
        Imf::RgbaOutputFile out(path.c_str(), Imf::Header(display, data), Imf::WRITE_RGBA);
        Imf::Array2D<Imf::Rgba> pixels(3, 5);
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 5; ++x) pixels[y][x] = Imf::Rgba(0.25f * x, 0.5f * y, 3.0f, 1.0f);
        out.setFrameBuffer(&pixels[0][0] - 10 - 20 * 5, 1, 5);
        out.writePixels(3);
    }
    Image back = read_exr(path);
    ASSERT_EQ(back.width, 5);
    ASSERT_EQ(back.height, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) EXPECT_EQ(back.at(x, y), gradient().at(x, y));
    EXPECT_NE(test::input_error_of([&] { read_exr(path + ".missing"); }).find("cannot read EXR"),
              std::string::npos);
}

TEST(ImageIo, PngIsSrgbEncoded) {
    test::TempDir dir;
    std::string path = (dir.path() / "a.png").string();
    Image image(2, 1);
    image.at(0, 0) = Color(0.5f);
    image.at(1, 0) = Color(0.0f, 1.0f, 4.0f);
    write_image(path, image, {});
    int w, h, n;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
    ASSERT_NE(data, nullptr);
    EXPECT_EQ(int(data[0]), 188);  // sRGB(0.5) = 0.7354
    EXPECT_EQ(int(data[4]), 255);
    EXPECT_EQ(int(data[5]), 255);  // clamped
    stbi_image_free(data);
}

TEST(ImageIo, UnknownExtensionIsAnError) {
    EXPECT_NE(test::input_error_of([] {
                  write_image("out.bmp", gradient(), {});
              }).find("unknown image format"),
              std::string::npos);
}

TEST(ImageIo, UndecodableTextureNamesItsSource) {
    const uint8_t junk[] = {1, 2, 3, 4, 5};
    std::string error =
        test::input_error_of([&] { decode_texture(junk, sizeof junk, "tex.png", true); });
    EXPECT_EQ(error.rfind("tex.png", 0), 0u) << error;
}

TEST(ToneMap, ExposureAndSrgb) {
    EXPECT_NEAR(srgb_encode(0.0031308f), 0.04045f, 1e-5f);
    EXPECT_NEAR(srgb_decode(srgb_encode(0.2f)), 0.2f, 1e-6f);
    Image image(1, 1);
    image.at(0, 0) = Color(0.25f);
    // One stop up doubles 0.25 to 0.5, which encodes to 188.
    EXPECT_EQ(to_display_rgb8(image, 1.0f, ToneMap::kClamp)[0], 188);
    // Reinhard maps 1 to 1/2.
    image.at(0, 0) = Color(1.0f);
    EXPECT_EQ(to_display_rgb8(image, 0.0f, ToneMap::kReinhard)[0], 188);
}

TEST(ToneMap, NormalImagesMapMinusOneToOneOntoBytes) {
    Image image(2, 1, ImageContent::kNormal);
    image.at(0, 0) = Color(1.0f, -1.0f, 0.0f);
    auto rgb = to_display_rgb8(image, 0.0f, ToneMap::kClamp);
    EXPECT_EQ(rgb[0], 255);
    EXPECT_EQ(rgb[1], 0);
    EXPECT_EQ(rgb[2], 128);
    EXPECT_EQ(rgb[3], 0);  // no hit: black
}

}  // namespace
}  // namespace glint
