#include "raster/msaa.h"

#include <array>

namespace glint {

namespace {

constexpr int64_t kSixteenth = kSubpixel / 16;

constexpr SampleOffset sixteenths(int x, int y) { return {x * kSixteenth, y * kSixteenth}; }

constexpr std::array<SampleOffset, 1> kOne = {sixteenths(0, 0)};
constexpr std::array<SampleOffset, 2> kTwo = {sixteenths(4, 4), sixteenths(-4, -4)};
constexpr std::array<SampleOffset, 4> kFour = {sixteenths(-2, -6), sixteenths(6, -2),
                                               sixteenths(-6, 2), sixteenths(2, 6)};
constexpr std::array<SampleOffset, 8> kEight = {
    sixteenths(1, -3), sixteenths(-1, 3),  sixteenths(5, 1), sixteenths(-3, -5),
    sixteenths(-5, 5), sixteenths(-7, -1), sixteenths(3, 7), sixteenths(7, -7)};

}  // namespace

std::span<const SampleOffset> msaa_pattern(int samples) {
    switch (samples) {
        case 2:
            return kTwo;
        case 4:
            return kFour;
        case 8:
            return kEight;
        default:
            return kOne;
    }
}

float shading_plane_at(const float plane[3], SampleOffset offset) {
    return plane[2] + (plane[0] * (float(offset.x) / float(kSubpixel)) +
                       plane[1] * (float(offset.y) / float(kSubpixel)));
}

bool triangle_at_sample(const TriangleEdges& t, SampleOffset offset, int width, int height,
                        TriangleEdges& out) {
    out = t;
    for (int k = 0; k < 3; ++k) {
        out.x[k] -= offset.x;
        out.y[k] -= offset.y;
    }
    for (int k = 0; k < 2; ++k) out.shading[k][2] = shading_plane_at(t.shading[k], offset);
    return set_pixel_bounds(out, width, height);
}

}  // namespace glint
