#include "raster/rasterizer.h"

#include <array>

#include "raster/tile_depth.h"

namespace glint {

Rasterizer::Rasterizer(FrameBuffer& target, int tile_size)
    : target_(&target), tile_size_(std::clamp(tile_size, 8, kMaxTileSize)) {}

Rasterizer::~Rasterizer() = default;

void Rasterizer::bin(uint32_t draw, size_t chunks) {
    const DrawGeometry& geometry = geometry_[draw];
    for (uint32_t c = 0; c < chunks; ++c)
        for (uint32_t i = 0; i < geometry.chunk_edges[c].size(); ++i) {
            const TriangleEdges& t = geometry.chunk_edges[c][i];
            for (int ty = t.min_y / tile_size_; ty <= t.max_y / tile_size_; ++ty)
                for (int tx = t.min_x / tile_size_; tx <= t.max_x / tile_size_; ++tx)
                    bins_[size_t(ty) * size_t(tiles_x_) + size_t(tx)].push_back({draw, c, i});
        }
}

void Rasterizer::finish(const Color* background) {
    if (draws_ == 0) {
        if (background) target_->clear(*background);
        return;
    }
    tbb::parallel_for(size_t(0), bins_.size(), [&](size_t b) { draw_tile(b, background); });
    for (auto& bin : bins_) bin.clear();
    // The shaders may point at what the caller owns only until now.
    for (uint32_t d = 0; d < draws_; ++d) shading_[d].reset();
    draws_ = 0;
}

void Rasterizer::draw_tile(size_t b, const Color* background) {
    const int tx = int(b % size_t(tiles_x_)), ty = int(b / size_t(tiles_x_));
    const Tile tile{tx * tile_size_, ty * tile_size_,
                    std::min((tx + 1) * tile_size_, target_->width()),
                    std::min((ty + 1) * tile_size_, target_->height())};
    if (background) {
        for (int y = tile.y0; y < tile.y1; ++y) {
            const size_t row = size_t(y) * size_t(target_->width());
            std::fill_n(target_->color.pixels.begin() + ptrdiff_t(row + size_t(tile.x0)),
                        tile.x1 - tile.x0, *background);
            std::fill_n(target_->inverse_w.begin() + ptrdiff_t(row + size_t(tile.x0)),
                        tile.x1 - tile.x0, 0.0f);
        }
    }
    const std::vector<TriangleRef>& bin = bins_[b];
    if (bin.empty()) return;
    thread_local TileDepth depth;
    depth.start(*target_, tile);
    auto triangle = [&](const TriangleRef& r) -> std::pair<const TriangleEdges&, const float*> {
        const DrawGeometry& g = geometry_[r.draw];
        return {g.chunk_edges[r.chunk][r.index],
                &g.chunk_varyings[r.chunk][size_t(r.index) * 3 * size_t(g.varyings)]};
    };
    // Shades the pixels the deferred triangles bin[first, last) won since the last time.
    uint32_t first = 0;
    auto shade_won = [&](uint32_t last) {
        depth.for_each_winner(first, last, [&](uint32_t k, const uint16_t* pixels, int count) {
            const auto [edges, varyings] = triangle(bin[k]);
            shading_[bin[k].draw]->shade(edges, varyings, pixels, count, tile, *target_);
        });
        first = last;
    };
    for (uint32_t k = 0; k < bin.size(); ++k) {
        const DrawShading& shading = *shading_[bin[k].draw];
        const auto [edges, varyings] = triangle(bin[k]);
        if (shading.opaque()) {
            depth.draw(edges, *target_, tile, k);
            continue;
        }
        shade_won(k);
        shading.forward(edges, varyings, tile, *target_);
        first = k + 1;
        depth.refresh(*target_, tile, edges);
    }
    shade_won(uint32_t(bin.size()));
}

}  // namespace glint
