#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "raster/shader.h"
#include "raster/triangle_setup.h"

namespace glint {

// What every pixel of one set-up triangle is computed from: the edge functions' steps per pixel
// (edge e is opposite corner e; positive inside) and the planes of the barycentrics and of the
// depth key (1/w in perspective; called inverse_w below for that case).
// Every stage that touches the triangle's pixels — depth, shading, forward drawing — evaluates
// them the same way, so a pixel gets the same bits whichever stage computes it.
struct TrianglePixels {
    const TriangleEdges& t;
    int64_t step_x[3], step_y[3];
    float inv_area;
    float dinv_w_dx, dinv_w_dy;  // the depth key's change per pixel (it is affine in screen space)

    explicit TrianglePixels(const TriangleEdges& triangle) : t(triangle) {
        for (int e = 0; e < 3; ++e) {
            const int a = (e + 1) % 3, b = (e + 2) % 3;
            step_x[e] = -(t.y[b] - t.y[a]) * kSubpixel;
            step_y[e] = (t.x[b] - t.x[a]) * kSubpixel;
        }
        inv_area = 1.0f / float(t.area);
        dinv_w_dx = (float(step_x[0]) * (t.depth[0] - t.depth[2]) +
                     float(step_x[1]) * (t.depth[1] - t.depth[2])) *
                    inv_area;
        dinv_w_dy = (float(step_y[0]) * (t.depth[0] - t.depth[2]) +
                     float(step_y[1]) * (t.depth[1] - t.depth[2])) *
                    inv_area;
    }

    // The edge functions, with their fill-rule bias, at pixel (x, y)'s centre: exact integers,
    // so stepping them from one pixel to the next gives the same values.
    void edges_at(int x, int y, int64_t w[3]) const {
        const int64_t px = int64_t(x) * kSubpixel + kSubpixel / 2,
                      py = int64_t(y) * kSubpixel + kSubpixel / 2;
        for (int e = 0; e < 3; ++e) {
            const int a = (e + 1) % 3, b = (e + 2) % 3;
            w[e] =
                (t.x[b] - t.x[a]) * (py - t.y[a]) - (t.y[b] - t.y[a]) * (px - t.x[a]) + t.bias[e];
        }
    }

    // The first two barycentrics of a covered pixel (without the bias, which only decides ties
    // on edges) and its depth key.
    float inverse_w(const int64_t w[3], float& b0, float& b1) const {
        b0 = float(w[0] - t.bias[0]) * inv_area;
        b1 = float(w[1] - t.bias[1]) * inv_area;
        const float b2 = 1.0f - b0 - b1;
        const float inv_w = b0 * t.depth[0] + b1 * t.depth[1] + b2 * t.depth[2];
        return (w[0] == 0) | (w[1] == 0) | (w[2] == 0) ? inverse_w_inside_edges(inv_w, w) : inv_w;
    }

    // The barycentrics the varyings are interpolated with at a pixel's centre (tile-local or
    // not: u and v are the centre less the triangle's reference pixel).
    static float shading_barycentric(const float plane[3], float u, float v) {
        return plane[0] * u + plane[1] * v + plane[2];
    }
    void shading_barycentrics(int x, int y, float& b0, float& b1) const {
        const float u = float(x - t.ref_x) + 0.5f, v = float(y - t.ref_y) + 0.5f;
        b0 = shading_barycentric(t.shading[0], u, v);
        b1 = shading_barycentric(t.shading[1], u, v);
    }

    // The largest 1/w any pixel of the triangle can get: its corners' (inverse_w stays within
    // them up to a few rounding steps), with a margin far above those.
    float nearest_inverse_w() const {
        return std::max({t.depth[0], t.depth[1], t.depth[2]}) * (1.0f + 1.0f / 65536.0f);
    }

    // inverse_w's result for a pixel with some w[e] == 0, from the plane's value `inv_w` there.
    // A pixel centre exactly on an edge belongs to the triangles on the side the fill rule
    // picks, as if the sample sat an infinitesimal step inside them. Two triangles on the same
    // side of an edge they share — a box's hidden side face and the front face it folds from,
    // where two boxes abut — then both cover the centre at the same depth, and the draw order,
    // not the geometry, would pick the one seen (a pixel-wide crack down the seam wherever the
    // edge runs through a column of centres). Taking 1/w a step inside instead, where the sample
    // notionally is, puts the hidden face behind. The step is one sub-pixel, the grid the
    // corners are snapped to, and the result stays within the triangle's own 1/w range: a sliver
    // a fraction of a pixel wide must not reach far nearer than its corners.
    float inverse_w_inside_edges(float inv_w, const int64_t w[3]) const {
        constexpr float kStep = 1.0f / float(kSubpixel);  // pixels
        for (int e = 0; e < 3; ++e) {
            if (w[e] != 0) continue;
            const float nx = float(step_x[e]), ny = float(step_y[e]);
            inv_w += kStep * (dinv_w_dx * nx + dinv_w_dy * ny) / std::sqrt(nx * nx + ny * ny);
        }
        return std::clamp(inv_w, std::min({t.depth[0], t.depth[1], t.depth[2]}),
                          std::max({t.depth[0], t.depth[1], t.depth[2]}));
    }
};

// The fragment at a covered pixel with shading barycentrics (b0, b1), handed to `shade`: the
// varyings interpolated perspective-correctly (v/w and 1/w are linear in screen space) and, for
// shaders that use them, their derivatives from the same planes one pixel to the right and one
// below. `varyings_over_w`: the three corners' varyings divided by w, S::kVaryings floats each.
template <Shader S, typename Shade>
auto shade_fragment(const S& shader, const TrianglePixels& p, const float* varyings_over_w,
                    float b0, float b1, const Shade& shade) {
    const TriangleEdges& t = p.t;
    const float* v0 = varyings_over_w;
    const float* v1 = v0 + S::kVaryings;
    const float* v2 = v1 + S::kVaryings;
    auto interpolate = [&](float c0, float c1, Varyings& out) {
        const float c2 = 1.0f - c0 - c1;
        const float to_perspective = 1.0f / (c0 * t.inv_w[0] + c1 * t.inv_w[1] + c2 * t.inv_w[2]);
        for (int i = 0; i < S::kVaryings; ++i)
            out.v[i] = (c0 * v0[i] + c1 * v1[i] + c2 * v2[i]) * to_perspective;
    };
    Varyings varyings;
    interpolate(b0, b1, varyings);
    if (!uses_derivatives(shader)) {
        static constexpr Varyings kNone{};
        return shade(Fragment{varyings, kNone, kNone, t.front_facing});
    }
    Varyings right, below, ddx, ddy;
    interpolate(b0 + t.shading[0][0], b1 + t.shading[1][0], right);
    interpolate(b0 + t.shading[0][1], b1 + t.shading[1][1], below);
    for (int i = 0; i < S::kVaryings; ++i) {
        ddx.v[i] = right.v[i] - varyings.v[i];
        ddy.v[i] = below.v[i] - varyings.v[i];
    }
    return shade(Fragment{varyings, ddx, ddy, t.front_facing});
}

// The shader's colour at a covered pixel (shade_fragment).
template <Shader S>
auto shade_pixel(const S& shader, const TrianglePixels& p, const float* varyings_over_w, float b0,
                 float b1) {
    return shade_fragment(shader, p, varyings_over_w, b0, b1,
                          [&](const Fragment& f) { return shader.pixel(f); });
}

}  // namespace glint
