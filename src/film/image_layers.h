#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "film/image.h"

namespace glint {

// A layer of an image besides its colour (an AOV: albedo, normal, depth…): its name and its
// channels' ("albedo" with R, G, B is written as the EXR channels albedo.R, albedo.G, albedo.B;
// an unnamed layer's channels are written as they are, like Z), values interleaved per pixel,
// rows from the top.
struct ImageLayer {
    std::string name;
    std::vector<std::string> channels;
    int width = 0, height = 0;
    std::vector<float> values;

    ImageLayer() = default;
    ImageLayer(std::string layer_name, std::vector<std::string> channel_names, int w, int h)
        : name(std::move(layer_name)),
          channels(std::move(channel_names)),
          width(w),
          height(h),
          values(size_t(w) * size_t(h) * channels.size(), 0.0f) {}

    float* at(int x, int y) {
        return values.data() + (size_t(y) * size_t(width) + size_t(x)) * channels.size();
    }
    const float* at(int x, int y) const {
        return values.data() + (size_t(y) * size_t(width) + size_t(x)) * channels.size();
    }
    // The channel's full name in a file: "layer.channel", or the channel alone.
    std::string channel_name(size_t c) const {
        return name.empty() ? channels[c] : name + "." + channels[c];
    }
};

// The pixels of `rect` of `layer`.
inline ImageLayer crop_layer(const ImageLayer& layer, const PixelRect& rect) {
    if (rect == PixelRect{0, 0, layer.width, layer.height}) return layer;
    ImageLayer out(layer.name, layer.channels, rect.width(), rect.height());
    const size_t n = layer.channels.size();
    for (int y = rect.y0; y < rect.y1; ++y)
        for (int x = rect.x0; x < rect.x1; ++x)
            std::copy_n(layer.at(x, y), n, out.at(x - rect.x0, y - rect.y0));
    return out;
}

}  // namespace glint
