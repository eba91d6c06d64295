#pragma once

#include <cstdint>
#include <functional>

namespace glint {

// A rectangle of pixels [x0, x1) × [y0, y1).
struct Tile {
    int x0, y0, x1, y1;
};

// Runs body on every tile of a width × height image, in parallel (as many threads as the
// ThreadLimit in force allows). Tiles are independent, so the result does not depend on the
// schedule as long as body writes only its own pixels. on_tile_done is called (serially) after each
// tile with the number of pixels finished so far.
void parallel_for_tiles(int width, int height, int tile_size,
                        const std::function<void(const Tile&)>& body,
                        const std::function<void(int64_t done, int64_t total)>& on_tile_done);

}  // namespace glint
