#include "io/environment_map.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/error.h"
#include "core/regular_file.h"
#include "io/file_reader.h"
#include "io/image_io.h"

namespace glint {

namespace {

constexpr int kMaxWidth = 16384, kMaxHeight = 8192;

std::string lowercase_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

void check_size(const std::string& path, int width, int height) {
    if (width < 1 || height < 1 || width > kMaxWidth || height > kMaxHeight)
        throw InputError(path, "",
                         "environment map of " + std::to_string(width) + "x" +
                             std::to_string(height) + " texels (at most " +
                             std::to_string(kMaxWidth) + "x" + std::to_string(kMaxHeight) + ")");
}

Texture read_rgbe(const std::string& path) {
    const std::string bytes = read_file(path);
    if (bytes.size() > size_t(std::numeric_limits<int>::max()))
        throw InputError(path, "", "file too large");
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    if (!stbi_is_hdr_from_memory(data, int(bytes.size())))
        throw InputError(path, "", "not a Radiance RGBE (.hdr) file");
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(data, int(bytes.size()), &width, &height, &channels))
        throw InputError(path, "", std::string("cannot decode: ") + stbi_failure_reason());
    check_size(path, width, height);
    float* pixels = stbi_loadf_from_memory(data, int(bytes.size()), &width, &height, &channels, 3);
    if (!pixels) throw InputError(path, "", std::string("cannot decode: ") + stbi_failure_reason());
    Texture t;
    t.width = width;
    t.height = height;
    t.texels.resize(size_t(width) * size_t(height));
    for (size_t i = 0; i < t.texels.size(); ++i)
        t.texels[i] = Vec4(pixels[3 * i], pixels[3 * i + 1], pixels[3 * i + 2], 1.0f);
    stbi_image_free(pixels);
    return t;
}

Texture from_image(const std::string& path, const Image& image) {
    check_size(path, image.width, image.height);
    Texture t;
    t.width = image.width;
    t.height = image.height;
    t.texels.reserve(image.pixels.size());
    for (Color c : image.pixels) t.texels.emplace_back(c, 1.0f);
    return t;
}

}  // namespace

Texture read_environment_map(const std::string& path, Diagnostics& diagnostics) {
    require_regular_file(path);
    const std::string ext = lowercase_extension(path);
    Texture map;
    if (ext == ".hdr")
        map = read_rgbe(path);
    else if (ext == ".exr")
        map = from_image(path, read_exr(path));
    else if (ext == ".pfm")
        map = from_image(path, read_pfm(path));
    else
        throw InputError(path, "",
                         "unknown environment map format '" + ext + "' (use .hdr, .exr or .pfm)");
    map.name = path;
    for (size_t i = 0; i < map.texels.size(); ++i) {
        const Vec4& t = map.texels[i];
        if (!(is_finite(Vec3(t)) && t.x >= 0.0f && t.y >= 0.0f && t.z >= 0.0f))
            throw InputError(path,
                             "texel (" + std::to_string(i % size_t(map.width)) + ", " +
                                 std::to_string(i / size_t(map.width)) + ")",
                             "radiance must be finite and not negative");
    }
    if (map.width != 2 * map.height)
        diagnostics.warn(path + ": environment map of " + std::to_string(map.width) + "x" +
                         std::to_string(map.height) +
                         " texels is not equirectangular (2:1); it is stretched to fit");
    return map;
}

void set_environment_map(Scene& scene, const std::string& path, float intensity,
                         float rotation_degrees, Diagnostics& diagnostics) {
    scene.textures.push_back(read_environment_map(path, diagnostics));
    scene.environment.map = int32_t(scene.textures.size() - 1);
    scene.environment.intensity = intensity;
    scene.environment.rotation_degrees = rotation_degrees;
}

}  // namespace glint
