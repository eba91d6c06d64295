#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "film/image.h"
#include "film/pixel_filter.h"
#include "film/splat.h"

namespace glint {

// Splats land anywhere on the film, so threads cannot own pixels; they own lanes instead: work
// is cut into this many lanes, each splatting into its own image, summed in order — the cut,
// not the thread count, fixes the rounding.
inline constexpr int kSplatLanes = 8;

// Items [first, last) of `count` that lane `lane` takes.
inline std::pair<uint64_t, uint64_t> lane_range(int lane, uint64_t count) {
    return {count * uint64_t(lane) / kSplatLanes, count * uint64_t(lane + 1) / kSplatLanes};
}

// The one film every ray method renders a pass into (pbrt's Film::AddSample / AddSplat): camera
// samples, one per pixel, drawn around the pixel centre with the filter's density so that each
// weighs 1 (the pixel loop writes them), or splats anywhere on the film, weighted by the filter,
// in lanes (light tracing, Metropolis). Passes add up, exactly, in a PartialFilm.
class Film {
  public:
    Film(int width, int height, PixelFilter filter) : filter_(filter), pass_(width, height) {}

    int width() const { return pass_.width; }
    int height() const { return pass_.height; }
    PixelFilter filter() const { return filter_; }

    // The pass's camera samples: pixel (x, y) is written by the one thread that renders it.
    Image& samples() { return pass_; }

    // Allocates the lanes on first use only: a progressive render clears them every pass.
    void clear_splats() {
        if (lanes_.empty()) lanes_.assign(kSplatLanes, Image(width(), height()));
        for (Image& lane : lanes_) std::fill(lane.pixels.begin(), lane.pixels.end(), Color(0.0f));
    }
    // `position` in pixels on the film; lane from 0 to kSplatLanes − 1 (clear_splats first).
    void add_splat(int lane, Vec2 position, Color value) {
        glint::add_splat(lanes_[size_t(lane)], filter_, position.x, position.y, value);
    }
    const Image& lane(int lane) const { return lanes_[size_t(lane)]; }
    // The lanes summed in order: the pass of a splatting method.
    const Image& sum_splats() {
        std::fill(pass_.pixels.begin(), pass_.pixels.end(), Color(0.0f));
        for (const Image& lane : lanes_)
            for (size_t i = 0; i < pass_.pixels.size(); ++i) pass_.pixels[i] += lane.pixels[i];
        return pass_;
    }

  private:
    PixelFilter filter_;
    Image pass_;
    std::vector<Image> lanes_;
};

}  // namespace glint
