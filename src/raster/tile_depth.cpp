#include "raster/tile_depth.h"

#include <algorithm>
#include <bit>

#include "core/vector_clones.h"
#include "raster/triangle_pixels.h"

namespace glint {

void TileDepth::start(const FrameBuffer& target, const Tile& tile) {
    width_ = tile.x1 - tile.x0;
    height_ = tile.y1 - tile.y0;
    samples_ = target.samples;
    for (int s = 0; s < samples_; ++s) {
        for (int y = 0; y < height_; ++y)
            std::fill_n(planes_[size_t(s)].won_by.begin() + y * kMaxTileSize, width_, kNone);
        for (int by = 0; by * kBlock < height_; ++by)
            for (int bx = 0; bx * kBlock < width_; ++bx) update_block(target, tile, bx, by, s);
    }
}

GLINT_VECTOR_CLONES
void TileDepth::update_block(const FrameBuffer& target, const Tile& tile, int bx, int by,
                             int sample) {
    const int x0 = tile.x0 + bx * kBlock, x1 = std::min(x0 + kBlock, tile.x1);
    const int y0 = tile.y0 + by * kBlock, y1 = std::min(y0 + kBlock, tile.y1);
    const float* depth = target.depth_plane(sample);
    float farthest = depth[size_t(y0) * size_t(target.width()) + size_t(x0)];
    if (x1 - x0 == kBlock) {
        // Column by column first, as vector lanes (depths are never NaN: the minimum is the
        // same in any order).
        float column[kBlock];
        std::fill_n(column, kBlock, farthest);
        for (int y = y0; y < y1; ++y) {
            const float* row = &depth[size_t(y) * size_t(target.width()) + size_t(x0)];
            for (int i = 0; i < kBlock; ++i) column[i] = row[i] < column[i] ? row[i] : column[i];
        }
        for (int i = 0; i < kBlock; ++i) farthest = std::min(farthest, column[i]);
    } else {
        for (int y = y0; y < y1; ++y) {
            const float* row = &depth[size_t(y) * size_t(target.width())];
            for (int x = x0; x < x1; ++x) farthest = std::min(farthest, row[x]);
        }
    }
    planes_[size_t(sample)].farthest[size_t(by * kBlocks + bx)] = farthest;
}

void TileDepth::refresh(const FrameBuffer& target, const Tile& tile, const TriangleEdges& t) {
    const int x0 = std::max(t.min_x, tile.x0), x1 = std::min(t.max_x, tile.x1 - 1);
    const int y0 = std::max(t.min_y, tile.y0), y1 = std::min(t.max_y, tile.y1 - 1);
    if (x0 > x1 || y0 > y1) return;
    for (int s = 0; s < samples_; ++s)
        for (int by = (y0 - tile.y0) / kBlock; by <= (y1 - tile.y0) / kBlock; ++by)
            for (int bx = (x0 - tile.x0) / kBlock; bx <= (x1 - tile.x0) / kBlock; ++bx)
                update_block(target, tile, bx, by, s);
}

void TileDepth::shading_points(const TriangleEdges& t, const Tile& tile, const uint16_t* pixels,
                               const uint8_t* masks, int count) {
    const TrianglePixels p(t);
    for (int i = 0; i < count; ++i) {
        const int pixel = pixels[i];
        int64_t w[3];
        p.edges_at(tile.x0 + pixel % kMaxTileSize, tile.y0 + pixel / kMaxTileSize, w);
        if ((w[0] | w[1] | w[2]) >= 0) {
            float b0, b1;
            p.shading_barycentrics(tile.x0 + pixel % kMaxTileSize, tile.y0 + pixel / kMaxTileSize,
                                   b0, b1);
            shading_[0][size_t(pixel)] = b0;
            shading_[1][size_t(pixel)] = b1;
            continue;
        }
        const Plane& first = planes_[size_t(std::countr_zero(unsigned(masks[i])))];
        shading_[0][size_t(pixel)] = first.barycentrics[0][size_t(pixel)];
        shading_[1][size_t(pixel)] = first.barycentrics[1][size_t(pixel)];
    }
}

// The depth test of one row of a block, the kBlock pixels from column x0 at once: every lane
// computes what inverse_w gives its pixel, branch-free, so that the loops become vector
// instructions; the rare pixels exactly on an edge are redone one by one. `w`: the edge
// functions at x0; `depth`: the target's 1/w at x0; `tile_row`: x0's tile-local index. Lanes
// outside columns [first, last] are not covered. Returns whether a pixel was won.
GLINT_VECTOR_CLONES
bool TileDepth::draw_row(const TrianglePixels& p, const int64_t w[3], int x0, int first, int last,
                         float* depth, int tile_row, uint32_t entry, Plane& plane, int y) {
    const TriangleEdges& t = p.t;
    alignas(32) float b0[kBlock], b1[kBlock], inv_w[kBlock], s0[kBlock], s1[kBlock];
    const float v = float(y - t.ref_y) + 0.5f;
    alignas(32) int32_t covered[kBlock], on_edge[kBlock];
    for (int i = 0; i < kBlock; ++i) {
        const int64_t w0 = w[0] + i * p.step_x[0], w1 = w[1] + i * p.step_x[1],
                      w2 = w[2] + i * p.step_x[2];
        const int x = x0 + i;
        covered[i] = ((w0 | w1 | w2) >= 0) & (x >= first) & (x <= last);
        on_edge[i] = covered[i] & ((w0 == 0) | (w1 == 0) | (w2 == 0));
        b0[i] = float(w0 - t.bias[0]) * p.inv_area;
        b1[i] = float(w1 - t.bias[1]) * p.inv_area;
        const float b2 = 1.0f - b0[i] - b1[i];
        inv_w[i] = b0[i] * t.depth[0] + b1[i] * t.depth[1] + b2 * t.depth[2];
        const float u = float(x - t.ref_x) + 0.5f;
        s0[i] = TrianglePixels::shading_barycentric(t.shading[0], u, v);
        s1[i] = TrianglePixels::shading_barycentric(t.shading[1], u, v);
    }
    int32_t any_on_edge = 0;
    for (int i = 0; i < kBlock; ++i) any_on_edge |= on_edge[i];
    if (any_on_edge) [[unlikely]]
        for (int i = 0; i < kBlock; ++i)
            if (on_edge[i]) {
                const int64_t lane[3] = {w[0] + i * p.step_x[0], w[1] + i * p.step_x[1],
                                         w[2] + i * p.step_x[2]};
                inv_w[i] = p.inverse_w_inside_edges(inv_w[i], lane);
            }
    uint32_t* won = &plane.won_by[size_t(tile_row)];
    float* won_b0 = &plane.barycentrics[0][size_t(tile_row)];
    float* won_b1 = &plane.barycentrics[1][size_t(tile_row)];
    int32_t wrote = 0;
    // Stores of every lane, the old value where the pixel is not won: the block lies wholly in
    // this thread's tile (the caller checks), and a select and a store vectorize where a
    // branch would not.
    for (int i = 0; i < kBlock; ++i) {
        const bool wins = covered[i] && inv_w[i] > depth[i];
        depth[i] = wins ? inv_w[i] : depth[i];
        won[i] = wins ? entry : won[i];
        won_b0[i] = wins ? s0[i] : won_b0[i];
        won_b1[i] = wins ? s1[i] : won_b1[i];
        wrote |= int32_t(wins);
    }
    return wrote != 0;
}

void TileDepth::draw(const TriangleEdges& t, FrameBuffer& target, const Tile& tile,
                     uint32_t entry) {
    if (samples_ == 1) return draw_plane(t, target, tile, entry, 0);
    const std::span<const SampleOffset> pattern = msaa_pattern(samples_);
    for (int s = 0; s < samples_; ++s) {
        TriangleEdges seen;
        if (triangle_at_sample(t, pattern[size_t(s)], target.width(), target.height(), seen))
            draw_plane(seen, target, tile, entry, s);
    }
}

void TileDepth::draw_plane(const TriangleEdges& t, FrameBuffer& target, const Tile& tile,
                           uint32_t entry, int sample) {
    Plane& plane = planes_[size_t(sample)];
    const int x0 = std::max(t.min_x, tile.x0), x1 = std::min(t.max_x, tile.x1 - 1);
    const int y0 = std::max(t.min_y, tile.y0), y1 = std::min(t.max_y, tile.y1 - 1);
    if (x0 > x1 || y0 > y1) return;
    const TrianglePixels p(t);
    const float nearest = p.nearest_inverse_w();
    const int width = target.width();
    float* depth_plane = target.depth_plane(sample);
    for (int by = (y0 - tile.y0) / kBlock; by <= (y1 - tile.y0) / kBlock; ++by)
        for (int bx = (x0 - tile.x0) / kBlock; bx <= (x1 - tile.x0) / kBlock; ++bx) {
            // Hidden: every pixel of the triangle would fail the depth test here.
            if (nearest <= plane.farthest[size_t(by * kBlocks + bx)]) continue;
            const int block_x0 = tile.x0 + bx * kBlock;
            const int bx0 = std::max(x0, block_x0), bx1 = std::min(x1, block_x0 + kBlock - 1);
            const int by0 = std::max(y0, tile.y0 + by * kBlock),
                      by1 = std::min(y1, tile.y0 + by * kBlock + kBlock - 1);
            int64_t row[3];
            p.edges_at(bx0, by0, row);
            // Outside: an edge function negative at all four corners is negative all over.
            bool outside = false;
            for (int e = 0; e < 3; ++e) {
                const int64_t dx = p.step_x[e] * (bx1 - bx0), dy = p.step_y[e] * (by1 - by0);
                outside =
                    outside || std::max({row[e], row[e] + dx, row[e] + dy, row[e] + dx + dy}) < 0;
            }
            if (outside) continue;
            bool wrote = false;
            if (block_x0 + kBlock <= tile.x1) {
                for (int e = 0; e < 3; ++e) row[e] -= p.step_x[e] * (bx0 - block_x0);
                for (int y = by0; y <= by1; ++y) {
                    wrote |= draw_row(p, row, block_x0, bx0, bx1,
                                      &depth_plane[size_t(y) * size_t(width) + size_t(block_x0)],
                                      (y - tile.y0) * kMaxTileSize + block_x0 - tile.x0, entry,
                                      plane, y);
                    for (int e = 0; e < 3; ++e) row[e] += p.step_y[e];
                }
            } else {
                // A block cut by the image's right edge: past it lie other tiles' pixels.
                for (int y = by0; y <= by1; ++y) {
                    int64_t w[3] = {row[0], row[1], row[2]};
                    float* depth = &depth_plane[size_t(y) * size_t(width)];
                    for (int x = bx0; x <= bx1; ++x) {
                        if ((w[0] | w[1] | w[2]) >= 0) {
                            float b0, b1;
                            const float inv_w = p.inverse_w(w, b0, b1);
                            if (inv_w > depth[x]) {
                                depth[x] = inv_w;
                                p.shading_barycentrics(x, y, b0, b1);
                                const size_t at =
                                    size_t((y - tile.y0) * kMaxTileSize + x - tile.x0);
                                plane.won_by[at] = entry;
                                plane.barycentrics[0][at] = b0;
                                plane.barycentrics[1][at] = b1;
                                wrote = true;
                            }
                        }
                        for (int e = 0; e < 3; ++e) w[e] += p.step_x[e];
                    }
                    for (int e = 0; e < 3; ++e) row[e] += p.step_y[e];
                }
            }
            if (wrote) update_block(target, tile, bx, by, sample);
        }
}

}  // namespace glint
