#include "film/pixel_filter.h"

#include <array>

#include "core/error.h"

namespace glint {

namespace {

constexpr int kTable = 1024;

// x_i with CDF(x_i) = i / kTable for the truncated Gaussian on [−r, r], by bisection on erf.
std::array<float, kTable + 1> gaussian_inverse_cdf() {
    std::array<float, kTable + 1> table{};
    const double s = kGaussianSigma * std::sqrt(2.0), edge = std::erf(kGaussianRadius / s);
    for (int i = 0; i <= kTable; ++i) {
        double p = double(i) / kTable, lo = -kGaussianRadius, hi = kGaussianRadius;
        for (int step = 0; step < 60; ++step) {
            double mid = 0.5 * (lo + hi);
            (0.5 * (std::erf(mid / s) / edge + 1.0) < p ? lo : hi) = mid;
        }
        table[size_t(i)] = float(0.5 * (lo + hi));
    }
    table[0] = -kGaussianRadius;
    table[kTable] = kGaussianRadius;
    return table;
}

float gaussian_offset(float u) {
    static const std::array<float, kTable + 1> table = gaussian_inverse_cdf();
    float x = u * kTable;
    int i = std::min(int(x), kTable - 1);
    float t = x - float(i);
    return table[size_t(i)] + t * (table[size_t(i) + 1] - table[size_t(i)]);
}

}  // namespace

Vec2 sample_filter_offset(PixelFilter filter, Vec2 u) {
    if (filter == PixelFilter::kBox) return u - Vec2(0.5f);
    if (filter == PixelFilter::kPoint) return Vec2(0.0f);
    return Vec2(gaussian_offset(u.x), gaussian_offset(u.y));
}

}  // namespace glint
