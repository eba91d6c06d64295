#pragma once

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/parallel.h"
#include "raster/frame_buffer.h"
#include "raster/shader.h"
#include "raster/triangle_pixels.h"
#include "raster/triangle_setup.h"

namespace glint {

// Indexed triangles in object space, as the vertex stage reads them.
struct DrawMesh {
    const std::vector<VertexInput>* vertices;
    const std::vector<uint32_t>* indices;  // three per triangle, counter-clockwise = front
};

// The software pipeline: vertex stage, clipping, set-up and binning into screen tiles as each
// draw is recorded; then, in finish(), every tile rasterized and shaded in parallel. A tile
// takes its triangles in submission order, so the image does not depend on the thread count.
// Depth test: the larger 1/w (FrameBuffer), the first of equal ones.
//
// Opaque draws (every fragment covers and writes depth) are shaded deferred: their triangles
// first only set each pixel's depth and which triangle won it, then each won pixel is shaded
// once — the image of drawing them one by one, without shading the fragments later hidden. The
// depth pass skips whole 8×8 blocks that are hidden (behind the farthest depth already there) or
// outside the triangle. Any other draw (blending, discarding, not writing depth) is drawn
// forward where it comes, after the pixels won so far are shaded.
//
// The set-up buffers and tile bins are kept between frames, so that frames after the first
// allocate little.
class Rasterizer {
  public:
    explicit Rasterizer(FrameBuffer& target, int tile_size = 32);
    ~Rasterizer();
    Rasterizer(const Rasterizer&) = delete;
    Rasterizer& operator=(const Rasterizer&) = delete;

    // Records a draw; the shader is copied and the target is not touched until finish().
    template <Shader S>
    void draw(const S& shader, const DrawMesh& mesh, CullMode cull);
    // Draws what was recorded into the target, which it first clears to `background` (and depth
    // to nothing) when one is given.
    void finish(const Color* background = nullptr);

    // How one recorded draw's pixels are coloured (implemented per shader type).
    class DrawShading {
      public:
        virtual ~DrawShading() = default;
        // Every fragment covers and writes depth: the draw can be shaded deferred.
        virtual bool opaque() const = 0;
        // Colours the listed pixels (indices within the tile, row-major) of the triangle.
        virtual void shade(const TriangleEdges& t, const float* varyings_over_w,
                           const uint16_t* pixels, int count, const Tile& tile,
                           FrameBuffer& target) const = 0;
        // Draws the triangle's fragments inside the tile, tested, shaded and written in turn.
        virtual void forward(const TriangleEdges& t, const float* varyings_over_w, const Tile& tile,
                             FrameBuffer& target) const = 0;
    };

  private:
    template <Shader S>
    class ShadingOf;
    // Bins refer to triangles by (draw, chunk, index), so the chunks are never copied together.
    struct TriangleRef {
        uint32_t draw, chunk, index;
    };
    struct DrawGeometry {
        std::vector<std::vector<TriangleEdges>> chunk_edges;
        std::vector<std::vector<float>> chunk_varyings;  // 3 × the shader's varyings each
        int varyings = 0;
    };
    void bin(uint32_t draw, size_t chunks);
    void draw_tile(size_t bin, const Color* background);

    FrameBuffer* target_;
    int tile_size_;
    int tiles_x_ = 0, tiles_y_ = 0;       // of the frame being recorded
    uint32_t draws_ = 0;                  // recorded since the last finish()
    std::vector<DrawGeometry> geometry_;  // the first draws_ are in use
    std::vector<std::unique_ptr<DrawShading>> shading_;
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
class Rasterizer::ShadingOf final : public Rasterizer::DrawShading {
  public:
    explicit ShadingOf(const S& shader) : shader_(shader) {}
    bool opaque() const override { return always_covers(shader_) && writes_depth(shader_); }
    void shade(const TriangleEdges& t, const float* varyings_over_w, const uint16_t* pixels,
               int count, const Tile& tile, FrameBuffer& target) const override {
        const TrianglePixels p(t);
        const int tile_width = tile.x1 - tile.x0, width = target.width();
        for (int i = 0; i < count; ++i) {
            const int x = tile.x0 + pixels[i] % tile_width, y = tile.y0 + pixels[i] / tile_width;
            int64_t w[3];
            p.edges_at(x, y, w);
            float b0, b1;
            p.inverse_w(w, b0, b1);
            target.color.pixels[size_t(y) * size_t(width) + size_t(x)] =
                Color(shade_pixel(shader_, p, varyings_over_w, b0, b1));
        }
    }
    void forward(const TriangleEdges& t, const float* varyings_over_w, const Tile& tile,
                 FrameBuffer& target) const override {
        const int x0 = std::max(t.min_x, tile.x0), x1 = std::min(t.max_x, tile.x1 - 1);
        const int y0 = std::max(t.min_y, tile.y0), y1 = std::min(t.max_y, tile.y1 - 1);
        if (x0 > x1 || y0 > y1) return;
        const TrianglePixels p(t);
        const int width = target.width();
        const bool depth_writes = writes_depth(shader_);
        int64_t row[3];
        p.edges_at(x0, y0, row);
        for (int y = y0; y <= y1; ++y) {
            int64_t w[3] = {row[0], row[1], row[2]};
            for (int x = x0; x <= x1; ++x) {
                if ((w[0] | w[1] | w[2]) >= 0) {
                    float b0, b1;
                    const float inv_w = p.inverse_w(w, b0, b1);
                    const size_t at = size_t(y) * size_t(width) + size_t(x);
                    float& nearest = target.inverse_w[at];
                    if (inv_w > nearest) {
                        const auto color = shade_pixel(shader_, p, varyings_over_w, b0, b1);
                        Color& pixel = target.color.pixels[at];
                        if constexpr (std::same_as<std::remove_const_t<decltype(color)>, Vec4>) {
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
                for (int e = 0; e < 3; ++e) w[e] += p.step_x[e];
            }
            for (int e = 0; e < 3; ++e) row[e] += p.step_y[e];
        }
    }

  private:
    S shader_;
};

template <Shader S>
void Rasterizer::draw(const S& shader, const DrawMesh& mesh, CullMode cull) {
    static_assert(S::kVaryings <= kMaxVaryings);
    if (draws_ == 0) {
        tiles_x_ = (target_->width() + tile_size_ - 1) / tile_size_;
        tiles_y_ = (target_->height() + tile_size_ - 1) / tile_size_;
        bins_.resize(size_t(tiles_x_) * size_t(tiles_y_));
    }
    const uint32_t draw = draws_++;
    if (geometry_.size() < draws_) {
        geometry_.resize(draws_);
        shading_.resize(draws_);
    }
    shading_[draw] = std::make_unique<ShadingOf<S>>(shader);
    DrawGeometry& geometry = geometry_[draw];
    geometry.varyings = S::kVaryings;
    const auto& indices = *mesh.indices;
    // Vertex stage and set-up in parallel chunks, kept in submission order; each triangle keeps
    // only the varyings its shader uses (3 × kVaryings floats).
    constexpr size_t kChunk = 4096;
    const size_t triangle_count = indices.size() / 3,
                 chunks = (triangle_count + kChunk - 1) / kChunk;
    if (geometry.chunk_edges.size() < chunks) {
        geometry.chunk_edges.resize(chunks);
        geometry.chunk_varyings.resize(chunks);
    }
    const int width = target_->width(), height = target_->height();
    tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
        std::vector<TriangleEdges>& edges = geometry.chunk_edges[c];
        std::vector<float>& varyings = geometry.chunk_varyings[c];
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
    bin(draw, chunks);
}

}  // namespace glint
