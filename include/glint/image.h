#pragma once

#include <string>
#include <vector>

#include "glint/export.h"

namespace glint::api {

// A linear float image with named channels, interleaved per pixel, row 0 at the top: "R", "G",
// "B", then the AOVs asked for ("albedo.R", …, "N.X", …, "Z", "P.X", …, "id.object",
// "id.material", "variance.R", …).
class GLINT_API Image {
  public:
    Image() = default;
    Image(int width, int height, std::vector<std::string> channels);

    int width() const { return width_; }
    int height() const { return height_; }
    int channel_count() const { return int(channels_.size()); }
    const std::vector<std::string>& channels() const { return channels_; }
    // The index of a channel by name; −1 where there is none.
    int channel(const std::string& name) const;

    float& at(int x, int y, int c) { return values_[index(x, y, c)]; }
    float at(int x, int y, int c) const { return values_[index(x, y, c)]; }
    std::vector<float>& values() { return values_; }
    const std::vector<float>& values() const { return values_; }

  private:
    size_t index(int x, int y, int c) const {
        return (size_t(y) * size_t(width_) + size_t(x)) * channels_.size() + size_t(c);
    }
    int width_ = 0, height_ = 0;
    std::vector<std::string> channels_;
    std::vector<float> values_;
};

// How write() stores an image: EXR keeps every channel (half when asked), PFM the colour, PNG
// the colour exposed by `exposure` stops, clamped and sRGB-encoded.
struct WriteOptions {
    float exposure = 0.0f;
    bool exr_half = false;
};

// By the extension: .exr, .pfm or .png. Throws Error for another extension, channels beyond
// the colour in anything but an EXR, or a file that cannot be written.
GLINT_API void write(const Image& image, const std::string& path, const WriteOptions& options = {});

}  // namespace glint::api
