#pragma once

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "core/parallel.h"
#include "raster/frame_buffer.h"
#include "raster/shader.h"
#include "raster/triangle_setup.h"

namespace glint {

// Indexed triangles in object space, as the vertex stage reads them.
struct DrawMesh {
    const std::vector<VertexInput>* vertices;
    const std::vector<uint32_t>* indices;  // three per triangle, counter-clockwise = front
};

// The software pipeline: vertex stage, clipping, setup, binning into screen tiles, and tiles
// rasterized and shaded in parallel (each tile draws its triangles in submission order, so the
// image does not depend on the thread count). Depth test: the larger 1/w (FrameBuffer).
// The set-up buffers and tile bins are kept between draws, so that a frame of many draws, and
// the frames after the first, allocate nothing.
class Rasterizer {
  public:
    explicit Rasterizer(FrameBuffer& target, int tile_size = 32)
        : target_(&target), tile_size_(tile_size) {}

    template <Shader S>
    void draw(const S& shader, const DrawMesh& mesh, CullMode cull);

  private:
    // `varyings_over_w`: the three corners' varyings divided by w, kVaryings floats each.
    template <Shader S>
    void rasterize(const S& shader, const TriangleEdges& t, const float* varyings_over_w,
                   const Tile& tile);

    // Bins refer to triangles by (chunk, index), so the chunks are never copied together.
    struct TriangleRef {
        uint32_t chunk, index;
    };
    FrameBuffer* target_;
    int tile_size_;
    std::vector<std::vector<TriangleEdges>> chunk_edges_;
    std::vector<std::vector<float>> chunk_varyings_;
    std::vector<std::vector<TriangleRef>> bins_;
};

// Runs the vertex function at most once per index while the vertex stays in a small
// direct-mapped cache, as GPUs' post-transform caches do: shared vertices of meshes drawn in
// order are transformed about once, and meshes whose corners are all distinct pay only a tag
// check. Which vertices hit does not change any result.
template <Shader S>
class PostTransformCache {
  public:
    PostTransformCache(const S& shader, const std::vector<VertexInput>& vertices)
        : shader_(shader), vertices_(vertices) {
        for (Entry& e : entries_) e.index = kEmpty;
    }
    // The triangle's three corners. Corners whose indices differ but share an entry would
    // evict each other before set-up reads them; those are copied to `spill`.
    void corners(const uint32_t index[3], const ClipVertex* out[3], ClipVertex spill[3]) {
        bool collide = false;
        for (int a = 0; a < 3; ++a)
            for (int b = a + 1; b < 3; ++b)
                collide = collide || (index[a] != index[b] && index[a] % kSize == index[b] % kSize);
        for (int k = 0; k < 3; ++k) {
            out[k] = get(index[k]);
            if (collide) {
                spill[k] = *out[k];
                out[k] = &spill[k];
            }
        }
    }

  private:
    static constexpr uint32_t kSize = 256, kEmpty = ~uint32_t(0);
    const ClipVertex* get(uint32_t index) {
        Entry& e = entries_[index % kSize];
        if (e.index != index) {
            e.vertex = shader_.vertex(vertices_[index]);
            e.index = index;
        }
        return &e.vertex;
    }
    struct Entry {
        uint32_t index;
        ClipVertex vertex;
    };
    const S& shader_;
    const std::vector<VertexInput>& vertices_;
    Entry entries_[kSize];
};

template <Shader S>
void Rasterizer::draw(const S& shader, const DrawMesh& mesh, CullMode cull) {
    static_assert(S::kVaryings <= kMaxVaryings);
    const auto& indices = *mesh.indices;
    // Vertex stage and set-up in parallel chunks, kept in submission order; each triangle keeps
    // only the varyings its shader uses (3 × kVaryings floats).
    constexpr size_t kChunk = 4096;
    const size_t triangle_count = indices.size() / 3,
                 chunks = (triangle_count + kChunk - 1) / kChunk;
    if (chunk_edges_.size() < chunks) {
        chunk_edges_.resize(chunks);
        chunk_varyings_.resize(chunks);
    }
    const int width = target_->width(), height = target_->height();
    tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
        std::vector<TriangleEdges>& edges = chunk_edges_[c];
        std::vector<float>& varyings = chunk_varyings_[c];
        edges.clear();
        varyings.clear();
        PostTransformCache<S> cache(shader, *mesh.vertices);
        for (size_t t = c * kChunk; t < std::min(triangle_count, (c + 1) * kChunk); ++t) {
            const ClipVertex* corners[3];
            ClipVertex spill[3];
            cache.corners(&indices[3 * t], corners, spill);
            ScreenTriangle out[kMaxSetupTriangles];
            int n = setup_triangles(corners, S::kVaryings, width, height, cull, out);
            for (int i = 0; i < n; ++i) {
                edges.push_back(out[i].edges);
                varyings.insert(varyings.end(), out[i].varyings_over_w,
                                out[i].varyings_over_w + 3 * S::kVaryings);
            }
        }
    });
    const int tiles_x = (width + tile_size_ - 1) / tile_size_;
    const int tiles_y = (height + tile_size_ - 1) / tile_size_;
    bins_.resize(size_t(tiles_x) * size_t(tiles_y));
    for (auto& bin : bins_) bin.clear();
    for (uint32_t c = 0; c < chunks; ++c)
        for (uint32_t i = 0; i < chunk_edges_[c].size(); ++i) {
            const TriangleEdges& t = chunk_edges_[c][i];
            for (int ty = t.min_y / tile_size_; ty <= t.max_y / tile_size_; ++ty)
                for (int tx = t.min_x / tile_size_; tx <= t.max_x / tile_size_; ++tx)
                    bins_[size_t(ty) * size_t(tiles_x) + size_t(tx)].push_back({c, i});
        }
    tbb::parallel_for(size_t(0), bins_.size(), [&](size_t b) {
        int tx = int(b % size_t(tiles_x)), ty = int(b / size_t(tiles_x));
        Tile tile{tx * tile_size_, ty * tile_size_, std::min((tx + 1) * tile_size_, width),
                  std::min((ty + 1) * tile_size_, height)};
        for (const TriangleRef& r : bins_[b])
            rasterize(shader, chunk_edges_[r.chunk][r.index],
                      &chunk_varyings_[r.chunk][size_t(r.index) * 3 * S::kVaryings], tile);
    });
}

// A pixel centre exactly on an edge belongs to the triangles on the side the top-left rule
// picks, as if the sample sat an infinitesimal step inside them. Two triangles on the same side
// of an edge they share — a box's hidden side face and the front face it folds from, where two
// boxes abut — then both cover the centre at the same depth, and the draw order, not the
// geometry, would pick the one seen (a pixel-wide crack down the seam wherever the edge runs
// through a column of centres). Taking 1/w a step inside instead, where the sample notionally
// is, puts the hidden face behind. The step is one sub-pixel, the grid the corners are snapped
// to, and the result stays within the triangle's own 1/w range: a sliver a fraction of a pixel
// wide must not reach far nearer than its corners. `w` are the edge functions at the centre;
// edge e has w[e] == 0 and its inward normal (step_x[e], step_y[e]).
inline float inverse_w_inside_edges(float inv_w, const TriangleEdges& t, const int64_t step_x[3],
                                    const int64_t step_y[3], const int64_t w[3], float dinv_w_dx,
                                    float dinv_w_dy) {
    constexpr float kStep = 1.0f / float(kSubpixel);  // pixels
    for (int e = 0; e < 3; ++e) {
        if (w[e] != 0) continue;
        const float nx = float(step_x[e]), ny = float(step_y[e]);
        inv_w += kStep * (dinv_w_dx * nx + dinv_w_dy * ny) / std::sqrt(nx * nx + ny * ny);
    }
    return std::clamp(inv_w, std::min({t.inv_w[0], t.inv_w[1], t.inv_w[2]}),
                      std::max({t.inv_w[0], t.inv_w[1], t.inv_w[2]}));
}

template <Shader S>
void Rasterizer::rasterize(const S& shader, const TriangleEdges& t, const float* varyings_over_w,
                           const Tile& tile) {
    const int x0 = std::max(t.min_x, tile.x0), x1 = std::min(t.max_x, tile.x1 - 1);
    const int y0 = std::max(t.min_y, tile.y0), y1 = std::min(t.max_y, tile.y1 - 1);
    if (x0 > x1 || y0 > y1) return;
    // Edge e is opposite corner e; its function is positive inside and steps by (a, b) per pixel.
    int64_t step_x[3], step_y[3], row[3];
    const int64_t px = int64_t(x0) * kSubpixel + kSubpixel / 2,
                  py = int64_t(y0) * kSubpixel + kSubpixel / 2;
    for (int e = 0; e < 3; ++e) {
        int a = (e + 1) % 3, b = (e + 2) % 3;
        step_x[e] = -(t.y[b] - t.y[a]) * kSubpixel;
        step_y[e] = (t.x[b] - t.x[a]) * kSubpixel;
        row[e] = (t.x[b] - t.x[a]) * (py - t.y[a]) - (t.y[b] - t.y[a]) * (px - t.x[a]) + t.bias[e];
    }
    const float inv_area = 1.0f / float(t.area);
    const int width = target_->width();
    const bool derivatives = uses_derivatives(shader);
    const bool depth_writes = writes_depth(shader);
    // The change of 1/w per pixel to the right and below (it is affine in screen space).
    const float dinv_w_dx = (float(step_x[0]) * (t.inv_w[0] - t.inv_w[2]) +
                             float(step_x[1]) * (t.inv_w[1] - t.inv_w[2])) *
                            inv_area,
                dinv_w_dy = (float(step_y[0]) * (t.inv_w[0] - t.inv_w[2]) +
                             float(step_y[1]) * (t.inv_w[1] - t.inv_w[2])) *
                            inv_area;
    for (int y = y0; y <= y1; ++y) {
        int64_t w[3] = {row[0], row[1], row[2]};
        for (int x = x0; x <= x1; ++x) {
            if ((w[0] | w[1] | w[2]) >= 0) {
                // Barycentrics without the bias, which only decides ties on edges.
                float b0 = float(w[0] - t.bias[0]) * inv_area,
                      b1 = float(w[1] - t.bias[1]) * inv_area;
                float b2 = 1.0f - b0 - b1;
                float inv_w = b0 * t.inv_w[0] + b1 * t.inv_w[1] + b2 * t.inv_w[2];
                if ((w[0] == 0) | (w[1] == 0) | (w[2] == 0))
                    inv_w =
                        inverse_w_inside_edges(inv_w, t, step_x, step_y, w, dinv_w_dx, dinv_w_dy);
                float& nearest = target_->inverse_w[size_t(y) * size_t(width) + size_t(x)];
                if (inv_w > nearest) {
                    const float* v0 = varyings_over_w;
                    const float* v1 = v0 + S::kVaryings;
                    const float* v2 = v1 + S::kVaryings;
                    // Perspective-correct: interpolate v/w and 1/w linearly in screen space.
                    auto interpolate = [&](float c0, float c1, Varyings& out) {
                        float c2 = 1.0f - c0 - c1;
                        float to_perspective =
                            1.0f / (c0 * t.inv_w[0] + c1 * t.inv_w[1] + c2 * t.inv_w[2]);
                        for (int i = 0; i < S::kVaryings; ++i)
                            out.v[i] = (c0 * v0[i] + c1 * v1[i] + c2 * v2[i]) * to_perspective;
                    };
                    Varyings varyings;
                    interpolate(b0, b1, varyings);
                    decltype(shader.pixel(std::declval<const Fragment&>())) color;
                    if (!derivatives) {
                        static constexpr Varyings kNone{};
                        color = shader.pixel(Fragment{varyings, kNone, kNone, t.front_facing});
                    } else {
                        // The varyings one pixel to the right and one below, from the same planes.
                        Varyings right, below, ddx, ddy;
                        interpolate(b0 + float(step_x[0]) * inv_area,
                                    b1 + float(step_x[1]) * inv_area, right);
                        interpolate(b0 + float(step_y[0]) * inv_area,
                                    b1 + float(step_y[1]) * inv_area, below);
                        for (int i = 0; i < S::kVaryings; ++i) {
                            ddx.v[i] = right.v[i] - varyings.v[i];
                            ddy.v[i] = below.v[i] - varyings.v[i];
                        }
                        color = shader.pixel(Fragment{varyings, ddx, ddy, t.front_facing});
                    }
                    Color& pixel = target_->color.at(x, y);
                    if constexpr (std::same_as<decltype(color), Vec4>) {
                        if (color.w > 0.0f) {
                            if (depth_writes) nearest = inv_w;
                            pixel = color.w >= 1.0f ? Color(color)
                                                    : glm::mix(pixel, Color(color), color.w);
                        }
                    } else {
                        nearest = inv_w;
                        pixel = color;
                    }
                }
            }
            for (int e = 0; e < 3; ++e) w[e] += step_x[e];
        }
        for (int e = 0; e < 3; ++e) row[e] += step_y[e];
    }
}

}  // namespace glint
