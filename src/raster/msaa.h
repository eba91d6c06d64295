#pragma once

#include <cstdint>
#include <span>

#include "raster/frame_buffer.h"
#include "raster/triangle_setup.h"

namespace glint {

// Multisample anti-aliasing: coverage and depth tested at several points of each pixel, the
// pixel shaded once per triangle that wins any of them, and the samples' colours averaged in
// linear light when the frame is finished (FrameBuffer).

// A sample's place off the pixel's centre, in sub-pixel units (1/kSubpixel of a pixel): whole
// units, so a triangle moved by it has exact edge functions again.
struct SampleOffset {
    int64_t x, y;
};

// Whether `samples` is a count with a pattern: 1, 2, 4 or 8.
constexpr bool is_msaa_count(int64_t samples) {
    return samples == 1 || samples == 2 || samples == 4 || samples == 8;
}

// Direct3D's standard sample patterns (rotated grids, sixteenths of a pixel off the centre), so
// that a count means the same coverage as on a GPU; one sample is the centre.
std::span<const SampleOffset> msaa_pattern(int samples);

// The triangle as sample `offset` sees it: moved by −offset, so that its edge functions and
// barycentrics at a pixel's centre are the original's at that pixel's sample, bit for bit, and
// every stage that tests centres tests the samples. Its pixel bounds are those whose sample may
// lie inside (false: none in the viewport).
bool triangle_at_sample(const TriangleEdges& t, SampleOffset offset, int width, int height,
                        TriangleEdges& out);
// The constant term of a shading barycentric's plane (TriangleEdges::shading) as the sample at
// `offset` sees it: the plane's value at the sample where the original has it at the centre.
float shading_plane_at(const float plane[3], SampleOffset offset);

}  // namespace glint
