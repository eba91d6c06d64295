// Zones as boxes (zone_steps.h).
#include <algorithm>

#include "visibility/zone_steps.h"

namespace glint {

std::vector<std::vector<Bounds3>> zone_boxes(const ZoneGrid& grid, const Basins& basins) {
    const std::vector<int32_t>& zone = basins.zone;
    std::vector<std::vector<Bounds3>> boxes(size_t(basins.count));
    std::vector<uint8_t> used(zone.size(), 0);
    const auto& size = grid.size();
    for (int32_t z = 0; z < size[2]; ++z)
        for (int32_t y = 0; y < size[1]; ++y)
            for (int32_t x = 0; x < size[0]; ++x) {
                const int64_t start = grid.index(x, y, z);
                const int32_t id = zone[size_t(start)];
                if (id == kInsideSolid || used[size_t(start)]) continue;
                // Cells of this zone not yet in a box, and cells inside solids (any zone may
                // hold them: no eye stands there and no sight line crosses them).
                auto fits = [&](int64_t c) {
                    return zone[size_t(c)] == kInsideSolid ||
                           (zone[size_t(c)] == id && !used[size_t(c)]);
                };
                int32_t x1 = x, y1 = y, z1 = z;
                while (x1 + 1 < size[0] && fits(grid.index(x1 + 1, y, z))) ++x1;
                auto row_fits = [&](int32_t yy, int32_t zz) {
                    for (int32_t xx = x; xx <= x1; ++xx)
                        if (!fits(grid.index(xx, yy, zz))) return false;
                    return true;
                };
                while (y1 + 1 < size[1] && row_fits(y1 + 1, z)) ++y1;
                auto slab_fits = [&](int32_t zz) {
                    for (int32_t yy = y; yy <= y1; ++yy)
                        if (!row_fits(yy, zz)) return false;
                    return true;
                };
                while (z1 + 1 < size[2] && slab_fits(z1 + 1)) ++z1;
                for (int32_t zz = z; zz <= z1; ++zz)
                    for (int32_t yy = y; yy <= y1; ++yy)
                        for (int32_t xx = x; xx <= x1; ++xx)
                            used[size_t(grid.index(xx, yy, zz))] = 1;
                Bounds3 box;
                box.grow(Vec3(float(grid.plane(0, x)), float(grid.plane(1, y)),
                              float(grid.plane(2, z))));
                box.grow(Vec3(float(grid.plane(0, x1 + 1)), float(grid.plane(1, y1 + 1)),
                              float(grid.plane(2, z1 + 1))));
                boxes[size_t(id)].push_back(box);
            }
    return boxes;
}

}  // namespace glint
