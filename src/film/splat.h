#pragma once

#include <cmath>

#include "film/image.h"
#include "film/pixel_filter.h"

namespace glint {

// Adds `value` at the continuous film position (px, py), in pixels, to the pixels the filter
// reaches, with the filter's weights: light tracing's camera connections and Metropolis samples,
// which land anywhere on the film rather than being drawn around a pixel centre.
inline void add_splat(Image& film, PixelFilter filter, float px, float py, Color value) {
    if (filter != PixelFilter::kGaussian) {
        film.at(int(px), int(py)) += value;
        return;
    }
    const int r = int(std::ceil(kGaussianRadius));
    for (int y = int(py) - r; y <= int(py) + r; ++y)
        for (int x = int(px) - r; x <= int(px) + r; ++x) {
            if (x < 0 || y < 0 || x >= film.width || y >= film.height) continue;
            float w = filter_weight_1d(filter, float(x) + 0.5f - px) *
                      filter_weight_1d(filter, float(y) + 0.5f - py);
            if (w > 0.0f) film.at(x, y) += w * value;
        }
}

}  // namespace glint
