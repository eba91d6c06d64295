#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "film/image.h"

namespace glint {

// The running sum of a progressive render: each pass adds one estimate per pixel (a sample, or
// the splats of one pass of light paths) and the image is the sum over the passes. Sums are kept
// in double precision, so thousands of passes add without losing the small ones, and passes are
// added in order, so the sum — and a checkpoint of it — is the same however the render was
// split or resumed.
struct Accumulator {
    int width = 0, height = 0;
    uint32_t passes = 0;
    std::vector<glm::dvec3> sum;

    Accumulator() = default;
    Accumulator(int w, int h) : width(w), height(h), sum(size_t(w) * size_t(h), glm::dvec3(0.0)) {}

    void add_pass(const Image& pass) {
        for (size_t i = 0; i < sum.size(); ++i) sum[i] += glm::dvec3(pass.pixels[i]);
        ++passes;
    }
    Image average() const {
        Image out(width, height);
        const double scale = passes > 0 ? 1.0 / passes : 0.0;
        for (size_t i = 0; i < sum.size(); ++i) out.pixels[i] = Color(sum[i] * scale);
        return out;
    }
};

}  // namespace glint
