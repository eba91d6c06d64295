#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/parallel.h"
#include "core/vector_clones.h"
#include "raster/fragment_batch.h"
#include "raster/frame_buffer.h"
#include "raster/g_buffer.h"
#include "raster/msaa.h"
#include "raster/post_transform_cache.h"
#include "raster/shader.h"
#include "raster/tile_depth.h"
#include "raster/triangle_pixels.h"
#include "raster/triangle_setup.h"

namespace glint {

// Indexed triangles in object space, as the vertex stage reads them.
struct DrawMesh {
    const std::vector<VertexInput>* vertices;
    const std::vector<uint32_t>* indices;  // three per triangle, counter-clockwise = front
};

// What the rasterizer does with one recorded draw that depends on its shader's type: the vertex
// stage and set-up of its triangles, and the colouring of their pixels.
class DrawShading {
  public:
    virtual ~DrawShading() = default;
    // Floats of varyings per corner.
    virtual int varyings() const = 0;
    // Triangles [first, first + count) of the mesh through the vertex stage, clipping, culling
    // and set-up, into `edges` and, 3 × varyings() floats each, `varyings` (both replaced).
    virtual void set_up(const DrawMesh& mesh, size_t first, size_t count, CullMode cull,
                        FillRule fill_rule, DepthKey depth, int64_t sample_reach, int width,
                        int height, std::vector<TriangleEdges>& edges,
                        std::vector<float>& varyings) const = 0;
    // Every fragment covers and writes depth: the draw can be shaded deferred.
    virtual bool opaque() const = 0;
    // Colours the listed pixels (tile-local y · kMaxTileSize + x) of the triangle, whose first
    // two barycentrics are b0[pixel] and b1[pixel].
    virtual void shade(const TriangleEdges& t, const float* varyings_over_w, const uint16_t* pixels,
                       int count, const float* b0, const float* b1, const Tile& tile,
                       FrameBuffer& target) const = 0;
    // Draws the triangle's fragments inside the tile, tested, shaded and written in turn.
    virtual void forward(const TriangleEdges& t, const float* varyings_over_w, const Tile& tile,
                         FrameBuffer& target) const = 0;
};

template <Shader S>
class ShadingOf final : public DrawShading {
  public:
    explicit ShadingOf(const S& shader) : shader_(shader) {}
    int varyings() const override { return S::kVaryings; }
    void set_up(const DrawMesh& mesh, size_t first, size_t count, CullMode cull, FillRule fill_rule,
                DepthKey depth, int64_t sample_reach, int width, int height,
                std::vector<TriangleEdges>& edges, std::vector<float>& varyings) const override {
        static_assert(S::kVaryings <= kMaxVaryings);
        edges.clear();
        varyings.clear();
        edges.reserve(count);
        varyings.reserve(count * 3 * S::kVaryings);
        PostTransformCache<S> cache(shader_, *mesh.vertices);
        const uint32_t* indices = mesh.indices->data();
        for (size_t t = first; t < first + count; ++t) {
            const ClipVertex* corners[3];
            ClipVertex spill[3];
            cache.corners(&indices[3 * t], corners, spill);
            ScreenTriangle out[kMaxSetupTriangles];
            const int n = setup_triangles(corners, S::kVaryings, width, height, cull, fill_rule,
                                          out, depth, sample_reach);
            for (int i = 0; i < n; ++i) {
                edges.push_back(out[i].edges);
                varyings.insert(varyings.end(), out[i].varyings_over_w,
                                out[i].varyings_over_w + 3 * S::kVaryings);
            }
        }
    }
    bool opaque() const override { return always_covers(shader_) && writes_depth(shader_); }
    void shade(const TriangleEdges& t, const float* varyings_over_w, const uint16_t* pixels,
               int count, const float* pixel_b0, const float* pixel_b1, const Tile& tile,
               FrameBuffer& target) const override {
        const TrianglePixels p(t);
        const size_t width = size_t(target.width());
        auto pixel_at = [&](int i, float& b0, float& b1) {
            const int x = tile.x0 + pixels[i] % kMaxTileSize,
                      y = tile.y0 + pixels[i] / kMaxTileSize;
            b0 = pixel_b0[pixels[i]];
            b1 = pixel_b1[pixels[i]];
            return size_t(y) * width + size_t(x);
        };
        if constexpr (BatchShader<S>)
            if (shades_batches(shader_))
                return shade_batches(t, varyings_over_w, pixel_at, count, target);
        for (int i = 0; i < count; ++i) {
            float b0, b1;
            const size_t at = pixel_at(i, b0, b1);
            const auto color = shade_at(p, varyings_over_w, b0, b1, target, at);
            if (!(GBufferWriter<S> && target.g_buffer)) target.color.pixels[at] = Color(color);
        }
    }
    // The pixels kBatch at a time; pixel_at(i, b0, b1) gives pixel i's place and barycentrics.
    template <typename PixelAt>
    GLINT_VECTOR_CLONES void shade_batches(const TriangleEdges& t, const float* varyings_over_w,
                                           const PixelAt& pixel_at, int count,
                                           FrameBuffer& target) const {
        FragmentBatch batch;
        batch.front_facing = t.front_facing;
        const uint32_t used = shader_.batch_varyings();
        ColorBatch colors;
        alignas(64) float b0[kBatch], b1[kBatch];
        size_t at[kBatch];
        for (int first = 0; first < count; first += kBatch) {
            batch.count = std::min(kBatch, count - first);
            for (int i = 0; i < kBatch; ++i) {
                if (i < batch.count) {
                    at[i] = pixel_at(first + i, b0[i], b1[i]);
                } else {
                    b0[i] = b0[0];
                    b1[i] = b1[0];
                }
            }
            interpolate_batch<S::kVaryings>(t, varyings_over_w, b0, b1, used, batch);
            shader_.pixels(batch, colors);
            for (int i = 0; i < batch.count; ++i)
                target.color.pixels[at[i]] = Color(colors.r[i], colors.g[i], colors.b[i]);
        }
    }
    // Each sample of the pixels in the tile tested for coverage and depth (one sample: the
    // centre), the pixel shaded once where any passes (at its centre when the triangle covers
    // it, otherwise at the first sample that passed), and that colour written to the samples
    // that passed.
    void forward(const TriangleEdges& t, const float* varyings_over_w, const Tile& tile,
                 FrameBuffer& target) const override {
        const int x0 = std::max(t.min_x, tile.x0), x1 = std::min(t.max_x, tile.x1 - 1);
        const int y0 = std::max(t.min_y, tile.y0), y1 = std::min(t.max_y, tile.y1 - 1);
        if (x0 > x1 || y0 > y1) return;
        const TrianglePixels p(t);
        const std::span<const SampleOffset> pattern = msaa_pattern(target.samples);
        // A sample's edge functions differ from the centre's by a constant per edge, and so do
        // its shading barycentrics.
        int64_t to_sample[kMaxMsaaSamples][3];
        float sample_plane[kMaxMsaaSamples][2][3];
        for (int s = 0; s < target.samples; ++s) {
            for (int e = 0; e < 3; ++e) {
                const int a = (e + 1) % 3, b = (e + 2) % 3;
                to_sample[s][e] = (t.x[b] - t.x[a]) * pattern[size_t(s)].y -
                                  (t.y[b] - t.y[a]) * pattern[size_t(s)].x;
            }
            for (int k = 0; k < 2; ++k) {
                sample_plane[s][k][0] = t.shading[k][0];
                sample_plane[s][k][1] = t.shading[k][1];
                sample_plane[s][k][2] = shading_plane_at(t.shading[k], pattern[size_t(s)]);
            }
        }
        const int width = target.width();
        int64_t row[3];
        p.edges_at(x0, y0, row);
        for (int y = y0; y <= y1; ++y) {
            int64_t w[3] = {row[0], row[1], row[2]};
            for (int x = x0; x <= x1; ++x) {
                const size_t at = size_t(y) * size_t(width) + size_t(x);
                unsigned passed = 0;
                float depth[kMaxMsaaSamples];
                int first = -1;
                for (int s = 0; s < target.samples; ++s) {
                    const int64_t ws[3] = {w[0] + to_sample[s][0], w[1] + to_sample[s][1],
                                           w[2] + to_sample[s][2]};
                    if ((ws[0] | ws[1] | ws[2]) < 0) continue;
                    float b0, b1;
                    depth[s] = p.inverse_w(ws, b0, b1);
                    if (!(depth[s] > target.depth_plane(s)[at])) continue;
                    if (passed == 0) first = s;
                    passed |= 1u << s;
                }
                if (passed != 0) {
                    float b0, b1;
                    if ((w[0] | w[1] | w[2]) >= 0) {
                        p.shading_barycentrics(x, y, b0, b1);
                    } else {
                        const float u = float(x - t.ref_x) + 0.5f, v = float(y - t.ref_y) + 0.5f;
                        b0 = TrianglePixels::shading_barycentric(sample_plane[first][0], u, v);
                        b1 = TrianglePixels::shading_barycentric(sample_plane[first][1], u, v);
                    }
                    const auto color = shade_at(p, varyings_over_w, b0, b1, target, at);
                    for (unsigned m = passed; m != 0; m &= m - 1) {
                        const int s = std::countr_zero(m);
                        write(color, depth[s], target.depth_plane(s)[at],
                              target.color_plane(s)[at]);
                    }
                }
                for (int e = 0; e < 3; ++e) w[e] += p.step_x[e];
            }
            for (int e = 0; e < 3; ++e) row[e] += p.step_y[e];
        }
    }

  private:
    // The fragment's colour, or, into a target with a G-buffer, its coverage with its surface
    // stored there.
    auto shade_at(const TrianglePixels& p, const float* varyings_over_w, float b0, float b1,
                  FrameBuffer& target, size_t at) const {
        if constexpr (GBufferWriter<S>)
            if (target.g_buffer)
                return shade_fragment(shader_, p, varyings_over_w, b0, b1, [&](const Fragment& f) {
                    return shader_.pixel(f, *target.g_buffer, at);
                });
        return shade_pixel(shader_, p, varyings_over_w, b0, b1);
    }
    // A forward fragment's colour (and depth, where it writes it) into a pixel or sample.
    template <typename C>
    void write(const C& color, float inv_w, float& nearest, Color& pixel) const {
        if constexpr (std::same_as<C, Vec4>) {
            if (color.w > 0.0f) {
                if (writes_depth(shader_)) nearest = inv_w;
                pixel = color.w >= 1.0f ? Color(color) : glm::mix(pixel, Color(color), color.w);
            }
        } else {
            nearest = inv_w;
            pixel = color;
        }
    }

    S shader_;
};

}  // namespace glint
