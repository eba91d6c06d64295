#include "raster/tile_depth.h"

#include <algorithm>

#include "raster/triangle_pixels.h"

namespace glint {

void TileDepth::start(const FrameBuffer& target, const Tile& tile) {
    width_ = tile.x1 - tile.x0;
    height_ = tile.y1 - tile.y0;
    for (int y = 0; y < height_; ++y)
        std::fill_n(won_by_.begin() + y * kMaxTileSize, width_, kNone);
    for (int by = 0; by * kBlock < height_; ++by)
        for (int bx = 0; bx * kBlock < width_; ++bx) update_block(target, tile, bx, by);
}

void TileDepth::update_block(const FrameBuffer& target, const Tile& tile, int bx, int by) {
    const int x0 = tile.x0 + bx * kBlock, x1 = std::min(x0 + kBlock, tile.x1);
    const int y0 = tile.y0 + by * kBlock, y1 = std::min(y0 + kBlock, tile.y1);
    float farthest = target.inverse_w[size_t(y0) * size_t(target.width()) + size_t(x0)];
    for (int y = y0; y < y1; ++y) {
        const float* row = &target.inverse_w[size_t(y) * size_t(target.width())];
        for (int x = x0; x < x1; ++x) farthest = std::min(farthest, row[x]);
    }
    farthest_[size_t(by * kBlocks + bx)] = farthest;
}

void TileDepth::refresh(const FrameBuffer& target, const Tile& tile, const TriangleEdges& t) {
    const int x0 = std::max(t.min_x, tile.x0), x1 = std::min(t.max_x, tile.x1 - 1);
    const int y0 = std::max(t.min_y, tile.y0), y1 = std::min(t.max_y, tile.y1 - 1);
    for (int by = (y0 - tile.y0) / kBlock; by <= (y1 - tile.y0) / kBlock; ++by)
        for (int bx = (x0 - tile.x0) / kBlock; bx <= (x1 - tile.x0) / kBlock; ++bx)
            update_block(target, tile, bx, by);
}

void TileDepth::draw(const TriangleEdges& t, FrameBuffer& target, const Tile& tile,
                     uint32_t entry) {
    const int x0 = std::max(t.min_x, tile.x0), x1 = std::min(t.max_x, tile.x1 - 1);
    const int y0 = std::max(t.min_y, tile.y0), y1 = std::min(t.max_y, tile.y1 - 1);
    if (x0 > x1 || y0 > y1) return;
    const TrianglePixels p(t);
    const float nearest = p.nearest_inverse_w();
    const int width = target.width();
    for (int by = (y0 - tile.y0) / kBlock; by <= (y1 - tile.y0) / kBlock; ++by)
        for (int bx = (x0 - tile.x0) / kBlock; bx <= (x1 - tile.x0) / kBlock; ++bx) {
            // Hidden: every pixel of the triangle would fail the depth test here.
            if (nearest <= farthest_[size_t(by * kBlocks + bx)]) continue;
            const int bx0 = std::max(x0, tile.x0 + bx * kBlock),
                      bx1 = std::min(x1, tile.x0 + bx * kBlock + kBlock - 1);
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
            for (int y = by0; y <= by1; ++y) {
                int64_t w[3] = {row[0], row[1], row[2]};
                float* depth = &target.inverse_w[size_t(y) * size_t(width)];
                for (int x = bx0; x <= bx1; ++x) {
                    if ((w[0] | w[1] | w[2]) >= 0) {
                        float b0, b1;
                        const float inv_w = p.inverse_w(w, b0, b1);
                        if (inv_w > depth[x]) {
                            depth[x] = inv_w;
                            const size_t at = size_t((y - tile.y0) * kMaxTileSize + x - tile.x0);
                            won_by_[at] = entry;
                            barycentrics_[0][at] = b0;
                            barycentrics_[1][at] = b1;
                            wrote = true;
                        }
                    }
                    for (int e = 0; e < 3; ++e) w[e] += p.step_x[e];
                }
                for (int e = 0; e < 3; ++e) row[e] += p.step_y[e];
            }
            if (wrote) update_block(target, tile, bx, by);
        }
}

}  // namespace glint
