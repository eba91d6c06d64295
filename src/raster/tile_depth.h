#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/parallel.h"
#include "raster/frame_buffer.h"
#include "raster/msaa.h"
#include "raster/triangle_setup.h"

namespace glint {

inline constexpr int kMaxTileSize = 64;

struct TrianglePixels;

// The deferred depth pass of one tile: which triangle (its entry in the tile's bin) won each
// pixel so far, and per 8×8 block the farthest depth stored (the smallest 1/w), so that a
// triangle wholly behind a block, or outside it, skips the block without testing its pixels.
// With several samples per pixel (FrameBuffer::samples) each sample has all of that, and is
// tested by the triangle as seen from the sample (triangle_at_sample).
class TileDepth {
  public:
    // A tile with nothing won yet over whatever depth the target holds.
    void start(const FrameBuffer& target, const Tile& tile);
    // The depth test of a triangle's pixels (samples) in the tile: where it is nearer, the
    // target's 1/w is set and the pixel (sample) is won by `entry`.
    void draw(const TriangleEdges& t, FrameBuffer& target, const Tile& tile, uint32_t entry);
    // After something else wrote depth under the triangle's bounds: the blocks there again.
    void refresh(const FrameBuffer& target, const Tile& tile, const TriangleEdges& t);

    // One sample per pixel: calls f(entry, pixels, count) once for each entry in [first, last)
    // that won pixels, with those pixels (tile-local y · kMaxTileSize + x, ascending); they are
    // no longer won afterwards.
    template <typename F>
    void for_each_winner(uint32_t first, uint32_t last, F&& f);
    // Several samples per pixel: calls f(entry, pixels, masks, count) likewise, with each pixel
    // where the entry won a sample and the samples it won there (bit s: sample s).
    template <typename F>
    void for_each_sample_winner(uint32_t first, uint32_t last, F&& f);

    // The shading barycentrics (TrianglePixels::shading_barycentrics) of each pixel's winner,
    // by tile-local pixel. With several samples: sample 0's.
    const float* barycentric(int which) const { return planes_[0].barycentrics[which].data(); }
    // Several samples: where each of the triangle's listed pixels is shaded — its centre when
    // the triangle covers it, otherwise the first sample it won there (so that the varyings are
    // never extrapolated past the triangle) — as two barycentrics by tile-local pixel.
    void shading_points(const TriangleEdges& t, const Tile& tile, const uint16_t* pixels,
                        const uint8_t* masks, int count);
    const float* shading_barycentric(int which) const { return shading_[which].data(); }

  private:
    static constexpr int kBlock = 8, kBlocks = kMaxTileSize / kBlock;
    static constexpr int kTilePixels = kMaxTileSize * kMaxTileSize;
    static constexpr uint32_t kNone = ~uint32_t(0);
    // What one sample of every pixel holds.
    struct Plane {
        std::array<uint32_t, kTilePixels> won_by;
        std::array<float, kBlocks * kBlocks> farthest;
        std::array<float, kTilePixels> barycentrics[2];
    };
    void draw_plane(const TriangleEdges& t, FrameBuffer& target, const Tile& tile, uint32_t entry,
                    int sample);
    void update_block(const FrameBuffer& target, const Tile& tile, int bx, int by, int sample);
    bool draw_row(const TrianglePixels& p, const int64_t w[3], int x0, int first, int last,
                  float* depth, int tile_row, uint32_t entry, Plane& plane, int y);

    int width_ = 0, height_ = 0;  // the tile's
    int samples_ = 1;
    std::array<Plane, kMaxMsaaSamples> planes_;
    std::vector<uint32_t> starts_, cursor_;
    // The winners' pixels sorted by entry: at most one per sample and pixel.
    std::array<uint16_t, kTilePixels * kMaxMsaaSamples> pixels_;
    std::array<uint8_t, kTilePixels * kMaxMsaaSamples> masks_;
    std::array<float, kTilePixels> shading_[2];
};

template <typename F>
void TileDepth::for_each_winner(uint32_t first, uint32_t last, F&& f) {
    if (first >= last) return;
    // A counting sort of the won pixels by entry.
    starts_.assign(size_t(last - first) + 1, 0);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const uint32_t entry = planes_[0].won_by[size_t(y * kMaxTileSize + x)];
            if (entry != kNone) ++starts_[entry - first + 1];
        }
    for (size_t e = 1; e < starts_.size(); ++e) starts_[e] += starts_[e - 1];
    if (starts_.back() == 0) return;
    cursor_.assign(starts_.begin(), starts_.end() - 1);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            uint32_t& entry = planes_[0].won_by[size_t(y * kMaxTileSize + x)];
            if (entry == kNone) continue;
            pixels_[cursor_[entry - first]++] = uint16_t(y * kMaxTileSize + x);
            entry = kNone;
        }
    for (uint32_t e = 0; e < last - first; ++e)
        if (starts_[e + 1] > starts_[e])
            f(first + e, &pixels_[starts_[e]], int(starts_[e + 1] - starts_[e]));
}

template <typename F>
void TileDepth::for_each_sample_winner(uint32_t first, uint32_t last, F&& f) {
    if (first >= last) return;
    // A counting sort of the (pixel, entry) pairs by entry; a pixel's samples won by one entry
    // make one pair, the first of them placing it.
    auto entry_at = [&](int s, int pixel) -> uint32_t& {
        return planes_[size_t(s)].won_by[size_t(pixel)];
    };
    auto first_of_entry = [&](int s, int pixel, uint32_t entry) {
        for (int earlier = 0; earlier < s; ++earlier)
            if (entry_at(earlier, pixel) == entry) return false;
        return true;
    };
    starts_.assign(size_t(last - first) + 1, 0);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const int pixel = y * kMaxTileSize + x;
            for (int s = 0; s < samples_; ++s) {
                const uint32_t entry = entry_at(s, pixel);
                if (entry != kNone && first_of_entry(s, pixel, entry)) ++starts_[entry - first + 1];
            }
        }
    for (size_t e = 1; e < starts_.size(); ++e) starts_[e] += starts_[e - 1];
    if (starts_.back() == 0) return;
    cursor_.assign(starts_.begin(), starts_.end() - 1);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const int pixel = y * kMaxTileSize + x;
            uint32_t slot[kMaxMsaaSamples];
            for (int s = 0; s < samples_; ++s) {
                const uint32_t entry = entry_at(s, pixel);
                if (entry == kNone) continue;
                slot[s] = kNone;
                for (int earlier = 0; earlier < s && slot[s] == kNone; ++earlier)
                    if (entry_at(earlier, pixel) == entry) slot[s] = slot[earlier];
                if (slot[s] == kNone) {
                    slot[s] = cursor_[entry - first]++;
                    pixels_[slot[s]] = uint16_t(pixel);
                    masks_[slot[s]] = 0;
                }
                masks_[slot[s]] |= uint8_t(1u << s);
            }
            for (int s = 0; s < samples_; ++s) entry_at(s, pixel) = kNone;
        }
    for (uint32_t e = 0; e < last - first; ++e)
        if (starts_[e + 1] > starts_[e])
            f(first + e, &pixels_[starts_[e]], &masks_[starts_[e]],
              int(starts_[e + 1] - starts_[e]));
}

}  // namespace glint
