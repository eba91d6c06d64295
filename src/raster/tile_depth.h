#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/parallel.h"
#include "raster/frame_buffer.h"
#include "raster/triangle_setup.h"

namespace glint {

inline constexpr int kMaxTileSize = 64;

struct TrianglePixels;

// The deferred depth pass of one tile: which triangle (its entry in the tile's bin) won each
// pixel so far, and per 8×8 block the farthest depth stored (the smallest 1/w), so that a
// triangle wholly behind a block, or outside it, skips the block without testing its pixels.
class TileDepth {
  public:
    // A tile with nothing won yet over whatever depth the target holds.
    void start(const FrameBuffer& target, const Tile& tile);
    // The depth test of a triangle's pixels in the tile: where it is nearer, the target's 1/w is
    // set and the pixel is won by `entry`.
    void draw(const TriangleEdges& t, FrameBuffer& target, const Tile& tile, uint32_t entry);
    // After something else wrote depth under the triangle's bounds: the blocks there again.
    void refresh(const FrameBuffer& target, const Tile& tile, const TriangleEdges& t);

    // Calls f(entry, pixels, count) once for each entry in [first, last) that won pixels, with
    // those pixels (tile-local y · kMaxTileSize + x, ascending); they are no longer won
    // afterwards.
    template <typename F>
    void for_each_winner(uint32_t first, uint32_t last, F&& f);

    // The first two barycentrics at which each pixel was won (TrianglePixels::inverse_w's), by
    // tile-local pixel: the pixel's shading needs them again.
    const float* barycentric(int which) const { return barycentrics_[which].data(); }

  private:
    static constexpr int kBlock = 8, kBlocks = kMaxTileSize / kBlock;
    static constexpr uint32_t kNone = ~uint32_t(0);
    void update_block(const FrameBuffer& target, const Tile& tile, int bx, int by);
    bool draw_row(const TrianglePixels& p, const int64_t w[3], int x0, int first, int last,
                  float* depth, int tile_row, uint32_t entry);

    int width_ = 0, height_ = 0;  // the tile's
    std::array<uint32_t, kMaxTileSize * kMaxTileSize> won_by_;
    std::array<float, kBlocks * kBlocks> farthest_;
    std::vector<uint32_t> starts_, cursor_;
    std::array<uint16_t, kMaxTileSize * kMaxTileSize> pixels_;
    std::array<float, kMaxTileSize * kMaxTileSize> barycentrics_[2];
};

template <typename F>
void TileDepth::for_each_winner(uint32_t first, uint32_t last, F&& f) {
    if (first >= last) return;
    // A counting sort of the won pixels by entry.
    starts_.assign(size_t(last - first) + 1, 0);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const uint32_t entry = won_by_[size_t(y * kMaxTileSize + x)];
            if (entry != kNone) ++starts_[entry - first + 1];
        }
    for (size_t e = 1; e < starts_.size(); ++e) starts_[e] += starts_[e - 1];
    if (starts_.back() == 0) return;
    cursor_.assign(starts_.begin(), starts_.end() - 1);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            uint32_t& entry = won_by_[size_t(y * kMaxTileSize + x)];
            if (entry == kNone) continue;
            pixels_[cursor_[entry - first]++] = uint16_t(y * kMaxTileSize + x);
            entry = kNone;
        }
    for (uint32_t e = 0; e < last - first; ++e)
        if (starts_[e + 1] > starts_[e])
            f(first + e, &pixels_[starts_[e]], int(starts_[e + 1] - starts_[e]));
}

}  // namespace glint
