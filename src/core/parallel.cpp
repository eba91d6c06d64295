#include "core/parallel.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>
#include <vector>

namespace glint {

void parallel_for_tiles(int width, int height, int tile_size,
                        const std::function<void(const Tile&)>& body,
                        const std::function<void(int64_t, int64_t)>& on_tile_done) {
    std::vector<Tile> tiles;
    for (int y = 0; y < height; y += tile_size)
        for (int x = 0; x < width; x += tile_size)
            tiles.push_back(
                {x, y, std::min(x + tile_size, width), std::min(y + tile_size, height)});

    const int64_t total = int64_t(width) * height;
    std::atomic<int64_t> done{0};
    std::mutex report_mutex;
    tbb::parallel_for(size_t(0), tiles.size(), [&](size_t i) {
        const Tile& t = tiles[i];
        body(t);
        int64_t finished = done += int64_t(t.x1 - t.x0) * (t.y1 - t.y0);
        if (on_tile_done) {
            std::lock_guard lock(report_mutex);
            on_tile_done(finished, total);
        }
    });
}

}  // namespace glint
