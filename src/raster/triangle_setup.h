#pragma once

#include <cstdint>

#include "raster/shader.h"

namespace glint {

enum class CullMode { kNone, kBack };

// Screen positions are snapped to 1/256 pixel (like GPUs' 8 sub-pixel bits) so that the edge
// functions are exact integers: pixels on an edge shared by two triangles go to exactly one of
// them by the top-left rule.
inline constexpr int kSubpixelBits = 8;
inline constexpr int64_t kSubpixel = int64_t(1) << kSubpixelBits;

// A triangle ready to rasterize: snapped screen corners ordered so that its area is positive,
// depth in [0, 1] (affine in screen space), 1/w and varyings/w (for perspective-correct
// interpolation), its clamped pixel bounds, and the top-left bias of each edge.
struct TriangleEdges {
    int64_t x[3], y[3];
    float z[3];
    float inv_w[3];
    int min_x, min_y, max_x, max_y;  // inclusive pixel bounds inside the viewport
    int64_t bias[3];                 // 0 for top-left edges, −1 otherwise
    int64_t area;                    // twice the area, in subpixel² units
    bool front_facing;               // counter-clockwise in normalised device coordinates
};

// The corners' varyings divided by w are packed corner after corner, `varying_count` floats
// each, so that only the varyings a shader uses are stored and copied.
struct ScreenTriangle {
    TriangleEdges edges;
    float varyings_over_w[3 * kMaxVaryings];
};

// Clips a clip-space triangle against the near and far planes and a guard band around the
// viewport (full Sutherland–Hodgman in homogeneous space), projects, culls and sets up the
// resulting triangles. Returns how many were written to `out` (at most kMaxSetupTriangles).
inline constexpr int kMaxSetupTriangles = 8;
int setup_triangles(const ClipVertex* const corners[3], int varying_count, int width, int height,
                    CullMode cull, ScreenTriangle out[kMaxSetupTriangles]);

}  // namespace glint
