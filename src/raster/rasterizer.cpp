#include "raster/rasterizer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>

#include "raster/tile_depth.h"

namespace glint {

Rasterizer::Rasterizer(FrameBuffer& target, int tile_size, FillRule fill_rule)
    : target_(&target), tile_size_(std::clamp(tile_size, 8, kMaxTileSize)), fill_rule_(fill_rule) {}

Rasterizer::~Rasterizer() = default;

void Rasterizer::set_up_chunks() {
    // Chunks small enough to share a frame of many small draws out between the threads, large
    // enough that each pays its post-transform cache's set-up many times over.
    constexpr size_t kChunk = 1024;
    chunk_count_ = 0;
    for (uint32_t d = 0; d < draws_.size(); ++d) {
        const size_t triangles = draws_[d].mesh.indices->size() / 3;
        for (size_t first = 0; first < triangles; first += kChunk) {
            if (chunk_count_ == chunks_.size()) chunks_.emplace_back();
            Chunk& chunk = chunks_[chunk_count_++];
            chunk.draw = d;
            chunk.first = first;
            chunk.count = std::min(kChunk, triangles - first);
        }
    }
    const int width = target_->width(), height = target_->height();
    // Multisampled triangles are kept, and binned, wherever a pixel's sample may lie inside.
    const int64_t sample_reach = target_->samples > 1 ? kSubpixel / 2 : 0;
    tbb::parallel_for(size_t(0), chunk_count_, [&](size_t c) {
        Chunk& chunk = chunks_[c];
        const RecordedDraw& draw = draws_[chunk.draw];
        draw.shading->set_up(draw.mesh, chunk.first, chunk.count, draw.cull, fill_rule_, depth_,
                             sample_reach, width, height, chunk.edges, chunk.varyings);
    });
}

void Rasterizer::bin() {
    tiles_x_ = (target_->width() + tile_size_ - 1) / tile_size_;
    tiles_y_ = (target_->height() + tile_size_ - 1) / tile_size_;
    bins_.resize(size_t(tiles_x_) * size_t(tiles_y_));
    for (auto& bin : bins_) bin.clear();
    for (uint32_t c = 0; c < chunk_count_; ++c)
        for (uint32_t i = 0; i < chunks_[c].edges.size(); ++i) {
            const TriangleEdges& t = chunks_[c].edges[i];
            for (int ty = t.min_y / tile_size_; ty <= t.max_y / tile_size_; ++ty)
                for (int tx = t.min_x / tile_size_; tx <= t.max_x / tile_size_; ++tx)
                    bins_[size_t(ty) * size_t(tiles_x_) + size_t(tx)].push_back({c, i});
        }
}

void Rasterizer::finish(const Color* background,
                        const std::function<void(const Tile&)>& tile_done) {
    set_up_chunks();
    bin();
    tbb::parallel_for(size_t(0), bins_.size(), [&](size_t b) {
        draw_tile(b, background);
        if (tile_done) tile_done(tile(b));
    });
    // The shaders may point at what the caller owns only until now.
    draws_.clear();
}

Tile Rasterizer::tile(size_t b) const {
    const int tx = int(b % size_t(tiles_x_)), ty = int(b / size_t(tiles_x_));
    return {tx * tile_size_, ty * tile_size_, std::min((tx + 1) * tile_size_, target_->width()),
            std::min((ty + 1) * tile_size_, target_->height())};
}

void Rasterizer::draw_tile(size_t b, const Color* background) {
    const Tile tile = this->tile(b);
    const std::vector<TriangleRef>& bin = bins_[b];
    auto shading = [&](const TriangleRef& r) -> const DrawShading& {
        return *draws_[chunks_[r.chunk].draw].shading;
    };
    // Where only opaque draws come, every pixel drawn is written once, by its shading: the
    // background goes only where nothing was, afterwards, so the tile's colours are written
    // once, not twice.
    const bool multisampled = target_->samples > 1;
    const bool all_opaque =
        !multisampled && std::all_of(bin.begin(), bin.end(),
                                     [&](const TriangleRef& r) { return shading(r).opaque(); });
    const size_t width = size_t(target_->width());
    auto row = [&](int y) { return ptrdiff_t(size_t(y) * width + size_t(tile.x0)); };
    if (background)
        for (int y = tile.y0; y < tile.y1; ++y) {
            for (int s = 0; s < target_->samples; ++s) {
                std::fill_n(target_->depth_plane(s) + row(y), tile.x1 - tile.x0, 0.0f);
                if (multisampled)
                    std::fill_n(target_->color_plane(s) + row(y), tile.x1 - tile.x0, *background);
            }
            if (!all_opaque || bin.empty())
                std::fill_n(target_->color.pixels.begin() + row(y), tile.x1 - tile.x0, *background);
        }
    if (bin.empty()) return;
    thread_local TileDepth depth;
    depth.start(*target_, tile);
    auto triangle = [&](const TriangleRef& r) -> std::pair<const TriangleEdges&, const float*> {
        const Chunk& c = chunks_[r.chunk];
        // data() + offset, not &varyings[offset]: a shader without varyings leaves it empty.
        return {c.edges[r.index],
                c.varyings.data() + size_t(r.index) * 3 * size_t(shading(r).varyings())};
    };
    // Shades the pixels the deferred triangles bin[first, last) won since the last time.
    uint32_t first = 0;
    auto shade_won = [&](uint32_t last) {
        if (!multisampled)
            depth.for_each_winner(first, last, [&](uint32_t k, const uint16_t* pixels, int count) {
                const auto [edges, varyings] = triangle(bin[k]);
                shading(bin[k]).shade(edges, varyings, pixels, count, depth.barycentric(0),
                                      depth.barycentric(1), tile, *target_);
            });
        else
            depth.for_each_sample_winner(
                first, last,
                [&](uint32_t k, const uint16_t* pixels, const uint8_t* masks, int count) {
                    // Shaded once per pixel into the resolved frame, which only passes the
                    // colour on to the samples won: it is resolved when the tile is done.
                    const auto [edges, varyings] = triangle(bin[k]);
                    depth.shading_points(edges, tile, pixels, masks, count);
                    shading(bin[k]).shade(edges, varyings, pixels, count,
                                          depth.shading_barycentric(0),
                                          depth.shading_barycentric(1), tile, *target_);
                    for (int i = 0; i < count; ++i) {
                        const size_t at = size_t(row(tile.y0 + pixels[i] / kMaxTileSize)) +
                                          size_t(pixels[i] % kMaxTileSize);
                        for (unsigned m = masks[i]; m != 0; m &= m - 1)
                            target_->color_plane(std::countr_zero(m))[at] =
                                target_->color.pixels[at];
                    }
                });
        first = last;
    };
    for (uint32_t k = 0; k < bin.size(); ++k) {
        const DrawShading& draw = shading(bin[k]);
        const auto [edges, varyings] = triangle(bin[k]);
        if (draw.opaque()) {
            depth.draw(edges, *target_, tile, k);
            continue;
        }
        shade_won(k);
        draw.forward(edges, varyings, tile, *target_);
        first = k + 1;
        depth.refresh(*target_, tile, edges);
    }
    shade_won(uint32_t(bin.size()));
    if (multisampled)
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = 0; x < tile.x1 - tile.x0; ++x) target_->resolve(size_t(row(y) + x));
    if (background && all_opaque)
        for (int y = tile.y0; y < tile.y1; ++y) {
            const float* depth_row = &target_->inverse_w[size_t(row(y))];
            Color* color_row = &target_->color.pixels[size_t(row(y))];
            for (int x = 0; x < tile.x1 - tile.x0; ++x)
                if (depth_row[x] == 0.0f) color_row[x] = *background;
        }
}

}  // namespace glint
