#pragma once

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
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
// image does not depend on the thread count). Depth test: less, with a float depth buffer.
class Rasterizer {
  public:
    explicit Rasterizer(FrameBuffer& target, int tile_size = 32)
        : target_(target), tile_size_(tile_size) {}

    template <Shader S>
    void draw(const S& shader, const DrawMesh& mesh, CullMode cull);

  private:
    template <Shader S>
    void rasterize(const S& shader, const ScreenTriangle& t, const Tile& tile);

    FrameBuffer& target_;
    int tile_size_;
};

template <Shader S>
void Rasterizer::draw(const S& shader, const DrawMesh& mesh, CullMode cull) {
    static_assert(S::kVaryings <= kMaxVaryings);
    const auto& vertices = *mesh.vertices;
    const auto& indices = *mesh.indices;
    std::vector<ClipVertex> clip(vertices.size());
    tbb::parallel_for(size_t(0), vertices.size(),
                      [&](size_t i) { clip[i] = shader.vertex(vertices[i]); });

    std::vector<ScreenTriangle> triangles;
    triangles.reserve(indices.size() / 3);
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const ClipVertex corners[3] = {clip[indices[t]], clip[indices[t + 1]],
                                       clip[indices[t + 2]]};
        ScreenTriangle out[kMaxSetupTriangles];
        int n =
            setup_triangles(corners, S::kVaryings, target_.width(), target_.height(), cull, out);
        triangles.insert(triangles.end(), out, out + n);
    }
    if (triangles.empty()) return;

    const int tiles_x = (target_.width() + tile_size_ - 1) / tile_size_;
    const int tiles_y = (target_.height() + tile_size_ - 1) / tile_size_;
    std::vector<std::vector<uint32_t>> bins(size_t(tiles_x) * size_t(tiles_y));
    for (uint32_t i = 0; i < triangles.size(); ++i) {
        const ScreenTriangle& t = triangles[i];
        for (int ty = t.min_y / tile_size_; ty <= t.max_y / tile_size_; ++ty)
            for (int tx = t.min_x / tile_size_; tx <= t.max_x / tile_size_; ++tx)
                bins[size_t(ty) * tiles_x + tx].push_back(i);
    }
    tbb::parallel_for(size_t(0), bins.size(), [&](size_t b) {
        int tx = int(b % size_t(tiles_x)), ty = int(b / size_t(tiles_x));
        Tile tile{tx * tile_size_, ty * tile_size_,
                  std::min((tx + 1) * tile_size_, target_.width()),
                  std::min((ty + 1) * tile_size_, target_.height())};
        for (uint32_t i : bins[b]) rasterize(shader, triangles[i], tile);
    });
}

template <Shader S>
void Rasterizer::rasterize(const S& shader, const ScreenTriangle& t, const Tile& tile) {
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
    const int width = target_.width();
    for (int y = y0; y <= y1; ++y) {
        int64_t w[3] = {row[0], row[1], row[2]};
        for (int x = x0; x <= x1; ++x) {
            if ((w[0] | w[1] | w[2]) >= 0) {
                // Barycentrics without the bias, which only decides ties on edges.
                float b0 = float(w[0] - t.bias[0]) * inv_area,
                      b1 = float(w[1] - t.bias[1]) * inv_area;
                float b2 = 1.0f - b0 - b1;
                float z = b0 * t.z[0] + b1 * t.z[1] + b2 * t.z[2];  // affine in screen space
                float& depth = target_.depth[size_t(y) * size_t(width) + size_t(x)];
                if (z < depth && z >= 0.0f) {
                    float one_over_w = b0 * t.inv_w[0] + b1 * t.inv_w[1] + b2 * t.inv_w[2];
                    float to_perspective = 1.0f / one_over_w;
                    Varyings varyings;
                    for (int i = 0; i < S::kVaryings; ++i)
                        varyings.v[i] =
                            (b0 * t.varyings_over_w[0].v[i] + b1 * t.varyings_over_w[1].v[i] +
                             b2 * t.varyings_over_w[2].v[i]) *
                            to_perspective;
                    depth = z;
                    target_.color.at(x, y) = shader.pixel(varyings);
                }
            }
            for (int e = 0; e < 3; ++e) w[e] += step_x[e];
        }
        for (int e = 0; e < 3; ++e) row[e] += step_y[e];
    }
}

}  // namespace glint
