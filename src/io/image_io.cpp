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
#include "core/file_writer.h"
#include "core/regular_file.h"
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
    std::string bytes;
    auto append = [](void* out, void* data, int size) {
        static_cast<std::string*>(out)->append(static_cast<const char*>(data), size_t(size));
    };
    if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, rgb.data(),
                                image.width * 3))
        throw InputError(path, "", "cannot encode the PNG");
    write_file(path, bytes);
}

// OpenEXR writes through a stream; this one keeps the file in memory, so that it reaches the
// disk the way every output does (write_file).
class MemoryStream : public Imf::OStream {
  public:
    MemoryStream() : Imf::OStream("memory") {}
    void write(const char c[], int n) override {
        if (position_ + size_t(n) > bytes.size()) bytes.resize(position_ + size_t(n));
        std::memcpy(bytes.data() + position_, c, size_t(n));
        position_ += size_t(n);
    }
    uint64_t tellp() override { return position_; }
    void seekp(uint64_t pos) override { position_ = size_t(pos); }
    std::string bytes;

  private:
    size_t position_ = 0;
};

// Every channel is written from a float plane of its own, converted to half where asked (the
// frame buffer's type must match the file's).
void write_exr(const std::string& path, const Image& image, std::span<const ImageLayer> layers,
               bool half_channels) {
    struct Plane {
        std::string name;
        std::vector<float> floats;
        std::vector<half> halves;
    };
    const size_t pixels = image.pixels.size();
    std::vector<Plane> planes;
    for (int c = 0; c < 3; ++c) {
        Plane& plane = planes.emplace_back(Plane{std::string(1, "RGB"[c]), {}, {}});
        plane.floats.resize(pixels);
        for (size_t i = 0; i < pixels; ++i) plane.floats[i] = image.pixels[i][c];
    }
    for (const ImageLayer& layer : layers)
        for (size_t c = 0; c < layer.channels.size(); ++c) {
            Plane& plane = planes.emplace_back(Plane{layer.channel_name(c), {}, {}});
            plane.floats.resize(pixels);
            for (size_t i = 0; i < pixels; ++i)
                plane.floats[i] = layer.values[i * layer.channels.size() + c];
        }
    std::string bytes;
    try {
        Imf::Header header(image.width, image.height);
        const Imf::PixelType type = half_channels ? Imf::HALF : Imf::FLOAT;
        for (const Plane& plane : planes) header.channels().insert(plane.name, Imf::Channel(type));
        MemoryStream stream;
        Imf::OutputFile file(stream, header);
        Imf::FrameBuffer frame;
        for (Plane& plane : planes) {
            char* base = reinterpret_cast<char*>(plane.floats.data());
            size_t component = sizeof(float);
            if (half_channels) {
                plane.halves.assign(plane.floats.begin(), plane.floats.end());
                base = reinterpret_cast<char*>(plane.halves.data());
                component = sizeof(half);
            }
            frame.insert(plane.name,
                         Imf::Slice(type, base, component, component * size_t(image.width)));
        }
        file.setFrameBuffer(frame);
        file.writePixels(image.height);
        bytes = std::move(stream.bytes);
    } catch (const std::exception& e) {
        throw InputError(path, "", std::string("cannot encode the EXR: ") + e.what());
    }
    write_file(path, bytes);
}

// PFM: "PF", width height, a negative scale for little-endian, rows from the bottom up.
void write_pfm(const std::string& path, const Image& image) {
    std::string bytes =
        "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
    for (int y = image.height - 1; y >= 0; --y)
        bytes.append(reinterpret_cast<const char*>(&image.at(0, y)),
                     sizeof(Color) * size_t(image.width));
    write_file(path, bytes);
}

// The data window's width and height; throws InputError for one glint will not allocate.
std::pair<int, int> data_window_size(const std::string& path, const Imath::Box2i& window) {
    const int64_t width = int64_t(window.max.x) - window.min.x + 1,
                  height = int64_t(window.max.y) - window.min.y + 1;
    if (width <= 0 || height <= 0 || width > (1 << 16) || height > (1 << 16))
        throw InputError(path, "dataWindow", "unusable image size");
    return {int(width), int(height)};
}

}  // namespace

void check_image_output(const std::string& path, bool layers) {
    const std::string ext = lower_extension(path);
    if (ext != ".png" && ext != ".exr" && ext != ".pfm")
        throw InputError(path, "", "unknown image format '" + ext + "' (use .png, .exr or .pfm)");
    if (layers && ext != ".exr")
        throw InputError(path, "",
                         "AOV layers (--aov) are written as channels of an EXR file: use .exr");
    prepare_output(path);
}

void write_image(const std::string& path, const Image& image, const ImageWriteOptions& options,
                 std::span<const ImageLayer> layers) {
    check_image_output(path, !layers.empty());
    const std::string ext = lower_extension(path);
    if (ext == ".png") return write_png(path, image, options);
    if (ext == ".exr") return write_exr(path, image, layers, options.exr_half);
    return write_pfm(path, image);
}

Image read_pfm(const std::string& path) {
    require_regular_file(path);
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
        const auto [width, height] = data_window_size(path, window);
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

std::vector<std::string> read_exr_channel_names(const std::string& path) {
    try {
        Imf::InputFile file(path.c_str());
        std::vector<std::string> names;
        for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
            names.emplace_back(it.name());
        return names;
    } catch (const std::exception& e) {
        throw InputError(path, "", std::string("cannot read EXR file: ") + e.what());
    }
}

std::vector<float> read_exr_channel(const std::string& path, const std::string& channel) {
    try {
        Imf::InputFile file(path.c_str());
        if (!file.header().channels().findChannel(channel))
            throw InputError(path, channel, "no such channel");
        const Imath::Box2i window = file.header().dataWindow();
        const auto [width, height] = data_window_size(path, window);
        std::vector<float> values(size_t(width) * size_t(height));
        char* base =
            reinterpret_cast<char*>(values.data()) -
            (ptrdiff_t(window.min.x) + ptrdiff_t(window.min.y) * width) * ptrdiff_t(sizeof(float));
        Imf::FrameBuffer frame;
        frame.insert(channel,
                     Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * size_t(width)));
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        return values;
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
