#include "shading/environment_light.h"

#include <algorithm>

namespace glint {

namespace {

// Running sums of `values` divided by their total, with a leading 0 and a last entry of exactly
// 1 (a uniform cdf where the total is 0).
void append_cdf(const double* values, int n, std::vector<float>& out) {
    double total = 0.0;
    for (int i = 0; i < n; ++i) total += values[i];
    out.push_back(0.0f);
    double running = 0.0;
    for (int i = 0; i < n; ++i) {
        running += values[i];
        out.push_back(float(total > 0.0 ? running / total : double(i + 1) / double(n)));
    }
    out.back() = 1.0f;
}

}  // namespace

template <typename Weight>
void EnvironmentLight::Table::build(int w, int h, Weight&& weight) {
    std::vector<double> power(size_t(w) * size_t(h));
    std::vector<double> rows(size_t(h), 0.0);
    double total = 0.0;
    for (int y = 0; y < h; ++y) {
        const double sin_theta = std::sin(kPi * (double(y) + 0.5) / double(h));
        for (int x = 0; x < w; ++x) {
            double& p = power[size_t(y) * size_t(w) + size_t(x)];
            p = weight(x, y) * sin_theta;
            rows[size_t(y)] += p;
        }
        total += rows[size_t(y)];
    }
    row_cdf.reserve(size_t(h) + 1);
    append_cdf(rows.data(), h, row_cdf);
    column_cdf.reserve(size_t(h) * size_t(w + 1));
    texel_probability.resize(power.size());
    for (int y = 0; y < h; ++y) {
        append_cdf(&power[size_t(y) * size_t(w)], w, column_cdf);
        for (int x = 0; x < w; ++x)
            texel_probability[size_t(y) * size_t(w) + size_t(x)] =
                float(power[size_t(y) * size_t(w) + size_t(x)] / total);
    }
}

EnvironmentLight::EnvironmentLight(const Scene& scene) {
    const Environment& env = scene.environment;
    EnvironmentView& v = view_;
    v.constant = scene.background;
    if (!env.has_map()) {
        luminance_integral_ = 4.0 * kPi * double(luminance(scene.background));
        return;
    }
    const Texture& map = scene.textures[size_t(env.map)];
    const int w = map.width, h = map.height;
    v.map = map.view();
    v.intensity = env.intensity;
    v.cos_rotation = std::cos(glm::radians(env.rotation_degrees));
    v.sin_rotation = std::sin(glm::radians(env.rotation_degrees));

    // The texels' luminance, and their power ∫ L dω (for choosing the environment among the
    // lights).
    std::vector<double> lum(size_t(w) * size_t(h));
    double total = 0.0;
    for (int y = 0; y < h; ++y) {
        double sin_theta = std::sin(kPi * (double(y) + 0.5) / double(h));
        for (int x = 0; x < w; ++x) {
            double l = std::max(0.0f, luminance(Color(map.texel(x, y)))) * double(env.intensity);
            lum[size_t(y) * size_t(w) + size_t(x)] = l;
            total += l * sin_theta;
        }
    }
    luminance_integral_ = total * (2.0 * kPi / double(w)) * (kPi / double(h));

    // Each texel's weight: the largest luminance of it and its eight neighbours (the bilinear
    // lookup anywhere in a texel mixes no others, so radiance / density stays bounded and a
    // one-texel sun cannot leak fireflies into its neighbours).
    std::vector<double> largest(lum.size(), 0.0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double& l = largest[size_t(y) * size_t(w) + size_t(x)];
            for (int j = std::max(0, y - 1); j <= std::min(h - 1, y + 1); ++j)
                for (int i = x - 1; i <= x + 1; ++i)
                    l = std::max(l, lum[size_t(j) * size_t(w) + size_t((i + w) % w)]);
        }
    const double mean = luminance_integral_ / (4.0 * kPi);  // over the sphere
    // Both distributions add a hundredth of the mean luminance, so that no direction is left
    // out; the compensated one first takes off the mean radiance over the sphere (zero where
    // the map is below it).
    const double floor = total > 0.0 ? 0.01 * total / double(lum.size()) : 1.0;
    power_.build(w, h,
                 [&](int x, int y) { return largest[size_t(y) * size_t(w) + size_t(x)] + floor; });
    compensated_.build(w, h, [&](int x, int y) {
        return std::max(0.0, largest[size_t(y) * size_t(w) + size_t(x)] - mean) + floor;
    });
    v.power = power_.view();
    v.compensated = compensated_.view();
}

}  // namespace glint
