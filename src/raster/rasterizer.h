#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/parallel.h"
#include "raster/draw_shading.h"
#include "raster/frame_buffer.h"
#include "raster/shader.h"
#include "raster/triangle_setup.h"

namespace glint {

// The software pipeline. Draws are recorded; finish() then runs, in parallel, the vertex stage,
// clipping and set-up of every draw's triangles (in chunks), bins them into screen tiles, and
// rasterizes and shades the tiles. A tile takes its triangles in submission order, so the image
// does not depend on the thread count. Depth test: the larger 1/w (FrameBuffer), the first of
// equal ones.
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
    static constexpr int kDefaultTileSize = 32;
    explicit Rasterizer(FrameBuffer& target, int tile_size = kDefaultTileSize,
                        FillRule fill_rule = FillRule::kTopLeft);
    ~Rasterizer();
    Rasterizer(const Rasterizer&) = delete;
    Rasterizer& operator=(const Rasterizer&) = delete;

    // The projection of the draws from now on: orthographic ones have w = 1 everywhere, and are
    // depth-tested by their z (DepthKey).
    void set_projection(bool orthographic) {
        depth_ = orthographic ? DepthKey::kOrthographicZ : DepthKey::kInverseW;
    }
    // Records a draw: the shader is copied; the mesh is read, and the target touched, only in
    // finish(), so the mesh must stay as it is until then.
    template <Shader S>
    void draw(const S& shader, const DrawMesh& mesh, CullMode cull) {
        draws_.push_back({mesh, cull, std::make_unique<ShadingOf<S>>(shader)});
    }
    // Draws what was recorded into the target, which it first clears to `background` (and depth
    // to nothing) when one is given. `tile_done`, when given, is called with each tile once it
    // is drawn (in parallel, on the thread that drew it, which may write that tile's pixels).
    void finish(const Color* background = nullptr,
                const std::function<void(const Tile&)>& tile_done = {});

  private:
    struct RecordedDraw {
        DrawMesh mesh;
        CullMode cull;
        std::unique_ptr<DrawShading> shading;
    };
    // A run of one draw's triangles set up together, and what came out.
    struct Chunk {
        uint32_t draw;
        size_t first, count;
        std::vector<TriangleEdges> edges;
        std::vector<float> varyings;
    };
    // Bins refer to set-up triangles by (chunk, index), so the chunks are never copied together.
    struct TriangleRef {
        uint32_t chunk, index;
    };
    void set_up_chunks();
    void bin();
    void draw_tile(size_t bin, const Color* background);
    Tile tile(size_t bin) const;

    FrameBuffer* target_;
    int tile_size_;
    FillRule fill_rule_;
    DepthKey depth_ = DepthKey::kInverseW;
    int tiles_x_ = 0, tiles_y_ = 0;
    std::vector<RecordedDraw> draws_;
    std::vector<Chunk> chunks_;  // the first chunk_count_ are this frame's
    size_t chunk_count_ = 0;
    std::vector<std::vector<TriangleRef>> bins_;
};

}  // namespace glint
