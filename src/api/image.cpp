#include <algorithm>

#include "api/api_errors.h"
#include "glint/image.h"
#include "io/image_io.h"

namespace glint::api {

Image::Image(int width, int height, std::vector<std::string> channels)
    : width_(width),
      height_(height),
      channels_(std::move(channels)),
      values_(size_t(width) * size_t(height) * channels_.size(), 0.0f) {}

int Image::channel(const std::string& name) const {
    const auto it = std::find(channels_.begin(), channels_.end(), name);
    return it == channels_.end() ? -1 : int(it - channels_.begin());
}

void write(const Image& image, const std::string& path, const WriteOptions& options) {
    with_errors([&] {
        const size_t n = size_t(image.channel_count());
        if (n < 3 || image.channels()[0] != "R" || image.channels()[1] != "G" ||
            image.channels()[2] != "B")
            throw InputError(path, "", "the image's first channels must be R, G, B");
        glint::Image colour(image.width(), image.height());
        for (size_t i = 0; i < colour.pixels.size(); ++i)
            colour.pixels[i] =
                Color(image.values()[i * n], image.values()[i * n + 1], image.values()[i * n + 2]);
        // The other channels, one layer each, named as they are.
        std::vector<ImageLayer> layers;
        for (size_t c = 3; c < n; ++c) {
            ImageLayer& layer = layers.emplace_back(
                "", std::vector<std::string>{image.channels()[c]}, image.width(), image.height());
            for (size_t i = 0; i < layer.values.size(); ++i)
                layer.values[i] = image.values()[i * n + c];
        }
        ImageWriteOptions write_options;
        write_options.exposure = options.exposure;
        write_options.exr_half = options.exr_half;
        write_image(path, colour, write_options, layers);
    });
}

}  // namespace glint::api
