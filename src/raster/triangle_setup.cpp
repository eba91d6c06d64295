#include "raster/triangle_setup.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

constexpr float kGuardBand = 4.0f;  // clip x and y at ±4w: screen coordinates stay small

// Signed distance of a clip-space point to plane k (inside when ≥ 0).
float plane_distance(const Vec4& p, int k) {
    switch (k) {
        case 0:
            return p.z + p.w;  // near: z ≥ −w
        case 1:
            return p.w - p.z;  // far: z ≤ w
        case 2:
            return p.x + kGuardBand * p.w;  // left guard band
        case 3:
            return kGuardBand * p.w - p.x;  // right
        case 4:
            return p.y + kGuardBand * p.w;  // bottom
        default:
            return kGuardBand * p.w - p.y;  // top
    }
}

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t, int varying_count) {
    ClipVertex out;
    out.position = a.position + t * (b.position - a.position);
    for (int i = 0; i < varying_count; ++i)
        out.varyings.v[i] = a.varyings.v[i] + t * (b.varyings.v[i] - a.varyings.v[i]);
    return out;
}

int64_t orient(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t px, int64_t py) {
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// Whether edge a → b owns the pixel centres on it. With y pointing down and the interior where
// the edge function is positive, a left edge goes up (b.y < a.y); a horizontal edge is a top
// edge, the interior below, when b.x > a.x, and a bottom edge when b.x < a.x.
bool owns_its_pixels(FillRule rule, int64_t ax, int64_t ay, int64_t bx, int64_t by) {
    if (ay == by) return rule == FillRule::kTopLeft ? bx > ax : bx < ax;
    return by < ay;
}

// Barycentrics 0 and 1 of the unsnapped corners (sx, sy) as planes over pixel centres, relative
// to corner 0's pixel (TriangleEdges::shading). Where the unsnapped corners are (nearly) in a
// line though the snapped ones are not, the snapped corners' planes instead.
void set_shading_planes(TriangleEdges& t, const float sx[3], const float sy[3]) {
    t.ref_x = int(t.x[0] >> kSubpixelBits);
    t.ref_y = int(t.y[0] >> kSubpixelBits);
    double x[3], y[3];
    for (int k = 0; k < 3; ++k) {
        x[k] = double(sx[k]) - t.ref_x;
        y[k] = double(sy[k]) - t.ref_y;
    }
    double d = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
    const double snapped = double(t.area) / double(kSubpixel * kSubpixel);
    if (!(d > 0.5 * snapped)) {
        for (int k = 0; k < 3; ++k) {
            x[k] = double(t.x[k]) / kSubpixel - t.ref_x;
            y[k] = double(t.y[k]) / kSubpixel - t.ref_y;
        }
        d = snapped;
    }
    // Barycentric k is the area of (p, corner k + 1, corner k + 2) over the whole.
    for (int k = 0; k < 2; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        t.shading[k][0] = float((y[a] - y[b]) / d);
        t.shading[k][1] = float((x[b] - x[a]) / d);
        t.shading[k][2] = float((x[a] * y[b] - x[b] * y[a]) / d);
    }
}

bool setup(const ClipVertex* const v[3], int varying_count, int width, int height, CullMode cull,
           FillRule fill_rule, DepthKey depth, int64_t sample_reach, ScreenTriangle& out) {
    TriangleEdges& t = out.edges;
    float sx[3], sy[3];
    for (int k = 0; k < 3; ++k) {
        const Vec4& p = v[k]->position;
        float inv_w = 1.0f / p.w;
        // Viewport: NDC x right, y up → pixels with y down; pixel (i, j) covers [i, i+1) × [j,
        // j+1).
        sx[k] = (p.x * inv_w * 0.5f + 0.5f) * float(width);
        sy[k] = (0.5f - p.y * inv_w * 0.5f) * float(height);
        t.x[k] = int64_t(std::llround(double(sx[k]) * double(kSubpixel)));
        t.y[k] = int64_t(std::llround(double(sy[k]) * double(kSubpixel)));
        t.inv_w[k] = inv_w;
        t.depth[k] = depth == DepthKey::kInverseW ? inv_w : 0.75f - 0.25f * p.z * inv_w;
        for (int i = 0; i < varying_count; ++i)
            out.varyings_over_w[k * varying_count + i] = v[k]->varyings.v[i] * inv_w;
    }
    int64_t area = orient(t.x[0], t.y[0], t.x[1], t.y[1], t.x[2], t.y[2]);
    if (area == 0) return false;
    // Counter-clockwise in NDC (the front face) is negative here, because screen y points down.
    if (area > 0 && cull == CullMode::kBack) return false;
    t.front_facing = area < 0;
    if (area < 0) {
        std::swap(t.x[1], t.x[2]);
        std::swap(t.y[1], t.y[2]);
        std::swap(t.inv_w[1], t.inv_w[2]);
        std::swap(t.depth[1], t.depth[2]);
        std::swap(sx[1], sx[2]);
        std::swap(sy[1], sy[2]);
        std::swap_ranges(out.varyings_over_w + varying_count,
                         out.varyings_over_w + 2 * varying_count,
                         out.varyings_over_w + 2 * varying_count);
        area = -area;
    }
    t.area = area;
    set_shading_planes(t, sx, sy);
    for (int e = 0; e < 3; ++e) {
        int a = (e + 1) % 3, b = (e + 2) % 3;  // edge e is opposite corner e
        t.bias[e] = owns_its_pixels(fill_rule, t.x[a], t.y[a], t.x[b], t.y[b]) ? 0 : -1;
    }
    return set_pixel_bounds(t, width, height, sample_reach);
}

}  // namespace

bool set_pixel_bounds(TriangleEdges& t, int width, int height, int64_t reach) {
    int64_t lo_x = std::min({t.x[0], t.x[1], t.x[2]}) - reach,
            hi_x = std::max({t.x[0], t.x[1], t.x[2]}) + reach;
    int64_t lo_y = std::min({t.y[0], t.y[1], t.y[2]}) - reach,
            hi_y = std::max({t.y[0], t.y[1], t.y[2]}) + reach;
    // Pixels whose centre (i + ½) may lie inside.
    t.min_x = int(std::max<int64_t>(0, (lo_x - kSubpixel / 2 + kSubpixel - 1) >> kSubpixelBits));
    t.min_y = int(std::max<int64_t>(0, (lo_y - kSubpixel / 2 + kSubpixel - 1) >> kSubpixelBits));
    t.max_x = int(std::min<int64_t>(width - 1, (hi_x - kSubpixel / 2) >> kSubpixelBits));
    t.max_y = int(std::min<int64_t>(height - 1, (hi_y - kSubpixel / 2) >> kSubpixelBits));
    return t.min_x <= t.max_x && t.min_y <= t.max_y;
}

int clip_polygon(ClipVertex polygon[kMaxClippedPolygon], int count, int varying_count) {
    ClipVertex buffer[kMaxClippedPolygon];
    for (int k = 0; k < 6 && count > 0; ++k) {
        int out = 0;
        for (int i = 0; i < count; ++i) {
            const ClipVertex& a = polygon[i];
            const ClipVertex& b = polygon[(i + 1) % count];
            float da = plane_distance(a.position, k), db = plane_distance(b.position, k);
            if (da >= 0.0f) buffer[out++] = a;
            // From the inside corner always: the two triangles that share an edge walk it in
            // opposite directions, and must still cut it at the same point.
            if ((da >= 0.0f) != (db >= 0.0f))
                buffer[out++] = da >= 0.0f ? lerp(a, b, da / (da - db), varying_count)
                                           : lerp(b, a, db / (db - da), varying_count);
        }
        count = out;
        std::copy(buffer, buffer + count, polygon);
    }
    return count;
}

int setup_triangles(const ClipVertex* const corners[3], int varying_count, int width, int height,
                    CullMode cull, FillRule fill_rule, ScreenTriangle out[kMaxSetupTriangles],
                    DepthKey depth, int64_t sample_reach) {
    bool inside = true;
    for (int k = 0; k < 6 && inside; ++k)
        for (int i = 0; i < 3; ++i)
            inside = inside && plane_distance(corners[i]->position, k) >= 0.0f;
    if (inside)  // the common case: no copies
        return setup(corners, varying_count, width, height, cull, fill_rule, depth, sample_reach,
                     out[0])
                   ? 1
                   : 0;
    ClipVertex polygon[kMaxClippedPolygon] = {*corners[0], *corners[1], *corners[2]};
    int count = clip_polygon(polygon, 3, varying_count);
    int written = 0;
    for (int i = 1; i + 1 < count && written < kMaxSetupTriangles; ++i) {
        const ClipVertex* fan[3] = {&polygon[0], &polygon[i], &polygon[i + 1]};
        if (setup(fan, varying_count, width, height, cull, fill_rule, depth, sample_reach,
                  out[written]))
            ++written;
    }
    return written;
}

}  // namespace glint
