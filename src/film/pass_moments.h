#pragma once

#include <cstdint>
#include <vector>

#include "film/image_layers.h"

namespace glint {

// The first two moments of the passes a render adds, per pixel and channel, for the variance
// of its mean (the `variance` AOV). Passes come in order in one process, so the double sums are
// the same on every run; a resumed render estimates the variance from the passes of its run.
class PassMoments {
  public:
    void add(const Image& pass) {
        if (sum_.empty()) {
            width_ = pass.width;
            height_ = pass.height;
            sum_.assign(pass.pixels.size(), glm::dvec3(0.0));
            squares_ = sum_;
        }
        for (size_t i = 0; i < pass.pixels.size(); ++i) {
            const glm::dvec3 v(pass.pixels[i]);
            sum_[i] += v;
            squares_[i] += v * v;
        }
        ++passes_;
    }
    uint32_t passes() const { return passes_; }

    // The unbiased sample variance of one pass over the passes seen, divided by the
    // `image_passes` the image averages: the variance of each pixel's mean. Zero below two.
    ImageLayer variance_of_mean(uint32_t image_passes) const {
        ImageLayer out("variance", {"R", "G", "B"}, width_, height_);
        if (passes_ < 2 || image_passes == 0) return out;
        const double n = double(passes_);
        for (size_t i = 0; i < sum_.size(); ++i) {
            const glm::dvec3 v =
                glm::max((squares_[i] - sum_[i] * sum_[i] / n) / (n - 1.0), glm::dvec3(0.0)) /
                double(image_passes);
            for (int c = 0; c < 3; ++c) out.values[3 * i + size_t(c)] = float(v[c]);
        }
        return out;
    }

  private:
    int width_ = 0, height_ = 0;
    uint32_t passes_ = 0;
    std::vector<glm::dvec3> sum_, squares_;
};

}  // namespace glint
