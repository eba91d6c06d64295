#pragma once

#include <cstdint>

#include "raster/raster_settings.h"
#include "raster/shader.h"

namespace glint {

enum class CullMode { kNone, kBack };

// What the depth test compares, nearer being larger: 1/w under a perspective projection (affine
// in screen space, and as precise far away as near), and under an orthographic one, where w is 1
// everywhere, 0.75 − z/4 of the normalised device z, which then is affine (the near plane 1, the
// far plane 0.5; 0 stays "nothing drawn").
enum class DepthKey : uint8_t { kInverseW, kOrthographicZ };

// Screen positions are snapped to 1/256 pixel (like GPUs' 8 sub-pixel bits) so that the edge
// functions are exact integers: pixels on an edge shared by two triangles go to exactly one of
// them by the fill rule.
inline constexpr int kSubpixelBits = 8;
inline constexpr int64_t kSubpixel = int64_t(1) << kSubpixelBits;

// A triangle ready to rasterize: snapped screen corners ordered so that its area is positive,
// 1/w (with varyings/w for perspective-correct interpolation), the depth test's key,
// its clamped pixel bounds, and the fill rule's bias of each edge.
//
// Coverage and depth come from the snapped corners (exact edge functions: watertight); the
// varyings are interpolated by the barycentrics of the corners as projected, unsnapped, as
// OpenGL implementations do (llvmpipe snaps only for coverage): `shading` holds barycentrics 0
// and 1 as planes over pixel centres, b = a·u + b·v + c with (u, v) the centre less the
// reference pixel (ref_x, ref_y), where the plane's values stay small.
struct TriangleEdges {
    int64_t x[3], y[3];
    float inv_w[3];       // for perspective-correct interpolation
    float depth[3];       // the depth test's key (DepthKey)
    float shading[2][3];  // a, b, c of shading barycentrics 0 and 1
    int ref_x, ref_y;
    int min_x, min_y, max_x, max_y;  // inclusive pixel bounds inside the viewport
    int64_t bias[3];                 // 0 for the edges that own their pixels, −1 otherwise
    int64_t area;                    // twice the area, in subpixel² units
    bool front_facing;               // counter-clockwise in normalised device coordinates
};

// The corners' varyings divided by w are packed corner after corner, `varying_count` floats
// each, so that only the varyings a shader uses are stored and copied.
struct ScreenTriangle {
    TriangleEdges edges;
    float varyings_over_w[3 * kMaxVaryings];
};

// Sets the triangle's pixel bounds from its corners: the pixels of a width × height viewport
// whose centre, or a point within `reach` sub-pixels of it in x and y, may lie inside. False
// when there are none.
bool set_pixel_bounds(TriangleEdges& t, int width, int height, int64_t reach = 0);

// Clips a convex clip-space polygon of `count` corners against the near and far planes and a
// guard band of ±4w around the viewport (Sutherland–Hodgman in homogeneous space), in place;
// returns the corners left. An edge is cut at a point that depends on its two ends only, not
// on the direction the polygon walks it, so triangles that share an edge share its cut.
inline constexpr int kMaxClippedPolygon = 3 + 6;  // each of the six planes adds at most one
int clip_polygon(ClipVertex polygon[kMaxClippedPolygon], int count, int varying_count);

// Clips a clip-space triangle against the near and far planes and a guard band around the
// viewport (full Sutherland–Hodgman in homogeneous space), projects, culls and sets up the
// resulting triangles. Returns how many were written to `out` (at most kMaxSetupTriangles).
// Their pixel bounds take in the pixels with a sample within `sample_reach` sub-pixels of the
// centre inside (multisampling's).
inline constexpr int kMaxSetupTriangles = 8;
int setup_triangles(const ClipVertex* const corners[3], int varying_count, int width, int height,
                    CullMode cull, FillRule fill_rule, ScreenTriangle out[kMaxSetupTriangles],
                    DepthKey depth = DepthKey::kInverseW, int64_t sample_reach = 0);

}  // namespace glint
