#include "io/image_io.h"

#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "io/file_reader.h"

namespace glint {

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

void write_png(const std::string& path, const Image& image, const ImageWriteOptions& options) {
    std::vector<uint8_t> rgb =
        options.png_linear
            ? to_linear_rgb8(image, options.dither)
            : to_display_rgb8(image, options.exposure, options.tone_map, options.dither);
    if (!stbi_write_png(path.c_str(), image.width, image.height, 3, rgb.data(), image.width * 3))
        throw InputError(path, "", "cannot write PNG file");
}

void write_exr(const std::string& path, const Image& image, bool half_channels) {
    try {
        Imf::Header header(image.width, image.height);
        Imf::PixelType type = half_channels ? Imf::HALF : Imf::FLOAT;
        for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(type));
        Imf::OutputFile file(path.c_str(), header);
        Imf::FrameBuffer frame;
        // The frame buffer's type must match the file's, so half output converts here.
        std::vector<half> halves;
        char* base = reinterpret_cast<char*>(const_cast<Color*>(image.pixels.data()));
        size_t component = sizeof(float);
        if (half_channels) {
            halves.reserve(image.pixels.size() * 3);
            for (const Color& c : image.pixels)
                halves.insert(halves.end(), {half(c.x), half(c.y), half(c.z)});
            base = reinterpret_cast<char*>(halves.data());
            component = sizeof(half);
        }
        const size_t x_stride = 3 * component, y_stride = x_stride * size_t(image.width);
        const char* names[] = {"R", "G", "B"};
        for (size_t ch = 0; ch < 3; ++ch)
            frame.insert(names[ch], Imf::Slice(type, base + ch * component, x_stride, y_stride));
        file.setFrameBuffer(frame);
        file.writePixels(image.height);
    } catch (const std::exception& e) {
        throw InputError(path, "", std::string("cannot write EXR file: ") + e.what());
    }
}

// PFM: "PF", width height, a negative scale for little-endian, rows from the bottom up.
void write_pfm(const std::string& path, const Image& image) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw InputError(path, "", "cannot open for writing");
    out << "PF\n" << image.width << " " << image.height << "\n-1.0\n";
    for (int y = image.height - 1; y >= 0; --y)
        out.write(reinterpret_cast<const char*>(&image.at(0, y)),
                  std::streamsize(sizeof(Color) * size_t(image.width)));
    if (!out) throw InputError(path, "", "cannot write PFM file");
}

}  // namespace

void write_image(const std::string& path, const Image& image, const ImageWriteOptions& options) {
    std::string ext = lower_extension(path);
    if (ext == ".png") return write_png(path, image, options);
    if (ext == ".exr") return write_exr(path, image, options.exr_half);
    if (ext == ".pfm") return write_pfm(path, image);
    throw InputError(path, "", "unknown image format '" + ext + "' (use .png, .exr or .pfm)");
}

Image read_pfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open file");
    std::string magic;
    int width = 0, height = 0;
    float scale = 0.0f;
    in >> magic >> width >> height >> scale;
    in.get();
    if (magic != "PF" || width <= 0 || height <= 0 || scale >= 0.0f)
        throw InputError(path, "header", "not a little-endian colour PFM file");
    Image image(width, height);
    for (int y = height - 1; y >= 0; --y)
        in.read(reinterpret_cast<char*>(&image.at(0, y)),
                std::streamsize(sizeof(Color) * size_t(width)));
    if (!in) throw InputError(path, "", "truncated PFM file");
    return image;
}

Image read_exr(const std::string& path) {
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
        if (width <= 0 || height <= 0 || width > (1 << 16) || height > (1 << 16))
            throw InputError(path, "dataWindow", "unusable image size");
        Image image(width, height);
        // The slices are addressed from the data window's origin, wherever it lies.
        char* base =
            reinterpret_cast<char*>(image.pixels.data()) -
            (ptrdiff_t(window.min.x) + ptrdiff_t(window.min.y) * width) * ptrdiff_t(sizeof(Color));
        Imf::FrameBuffer frame;
        const char* names[] = {"R", "G", "B"};
        for (size_t ch = 0; ch < 3; ++ch)
            frame.insert(names[ch], Imf::Slice(Imf::FLOAT, base + ch * sizeof(float), sizeof(Color),
                                               sizeof(Color) * size_t(width), 1, 1, 0.0));
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        return image;
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path, "", std::string("cannot read EXR file: ") + e.what());
    }
}

Texture decode_texture(const uint8_t* data, size_t size, const std::string& source, bool srgb) {
    if (size > size_t(std::numeric_limits<int>::max()))
        throw InputError(source, "", "image data too large");
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(data, int(size), &width, &height, &channels))
        throw InputError(source, "", std::string("cannot decode image: ") + stbi_failure_reason());
    constexpr int64_t kMaxTexels = int64_t(1) << 28;
    if (int64_t(width) * height > kMaxTexels)
        throw InputError(source, "",
                         "image of " + std::to_string(width) + "x" + std::to_string(height) +
                             " texels is too large");
    stbi_uc* pixels = stbi_load_from_memory(data, int(size), &width, &height, &channels, 4);
    if (!pixels)
        throw InputError(source, "", std::string("cannot decode image: ") + stbi_failure_reason());
    Texture texture;
    texture.name = source;
    texture.width = width;
    texture.height = height;
    texture.texels.resize(size_t(width) * size_t(height));
    float decode[256];
    for (int i = 0; i < 256; ++i)
        decode[i] = srgb ? srgb_decode(float(i) / 255.0f) : float(i) / 255.0f;
    for (size_t i = 0; i < texture.texels.size(); ++i) {
        const stbi_uc* p = pixels + 4 * i;
        texture.texels[i] = Vec4(decode[p[0]], decode[p[1]], decode[p[2]], float(p[3]) / 255.0f);
    }
    stbi_image_free(pixels);
    return texture;
}

Texture read_texture(const std::string& path, bool srgb) {
    std::string bytes = read_file(path);
    return decode_texture(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), path, srgb);
}

}  // namespace glint
