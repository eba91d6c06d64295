// Zones as boxes (zone_steps.h).
#include <algorithm>
#include <array>

#include "visibility/zone_steps.h"

namespace glint {

namespace {

// What lies outside the grid is empty space, seen into only through the grid's outer faces:
// when the cells on those faces all belong to one zone (the outdoors), the space outside is
// that zone's too, out to four times the grid's size, so that an eye above or below the level
// is in a zone rather than in none (which would show everything).
void add_outside(const ZoneGrid& grid, const Basins& basins,
                 std::vector<std::vector<Bounds3>>& boxes) {
    const auto& size = grid.size();
    int32_t outside = kInsideSolid;
    bool one = true;
    for (int a = 0; a < 3 && one; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int32_t side : {0, size[a] - 1})
            for (int32_t k = 0; k < size[c] && one; ++k)
                for (int32_t j = 0; j < size[b] && one; ++j) {
                    std::array<int32_t, 3> at;
                    at[size_t(a)] = side;
                    at[size_t(b)] = j;
                    at[size_t(c)] = k;
                    const int32_t z = basins.zone[size_t(grid.index(at[0], at[1], at[2]))];
                    if (z == kInsideSolid) continue;
                    if (outside == kInsideSolid) outside = z;
                    one = z == outside;
                }
    }
    if (!one || outside == kInsideSolid) return;
    Bounds3 inner;
    inner.grow(Vec3(float(grid.plane(0, 0)), float(grid.plane(1, 0)), float(grid.plane(2, 0))));
    inner.grow(Vec3(float(grid.plane(0, size[0])), float(grid.plane(1, size[1])),
                    float(grid.plane(2, size[2]))));
    const Vec3 e = inner.extent();
    const Vec3 margin(4.0f * std::max({e.x, e.y, e.z}));
    const Bounds3 outer{inner.min - margin, inner.max + margin};
    // Six slabs around the grid: below and above it in x, then y, then z, each within the last.
    for (int a = 0; a < 3; ++a) {
        Bounds3 low = outer, high = outer;
        for (int k = 0; k < a; ++k) {
            low.min[k] = high.min[k] = inner.min[k];
            low.max[k] = high.max[k] = inner.max[k];
        }
        low.max[a] = inner.min[a];
        high.min[a] = inner.max[a];
        boxes[size_t(outside)].push_back(low);
        boxes[size_t(outside)].push_back(high);
    }
}

// A box's side that lies wholly on solid faces (the mid-plane of an outer wall) ends half the
// faces' depth of matter short of it (zone_grid.h), inside the box: an object that only touches
// the side from inside the solids — an inner wall's end in an outer wall — is not the zone's,
// while one that reaches into the box (out of the solids) still is.
void end_short_of_solid_faces(const ZoneGrid& grid, std::array<int32_t, 3> lo,
                              std::array<int32_t, 3> hi, Bounds3& box) {
    const auto& size = grid.size();
    const float shrink = float(0.5 * kFaceDepth * grid.cell());
    for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int side = 0; side < 2; ++side) {
            const int32_t plane = side ? hi[size_t(a)] + 1 : lo[size_t(a)];
            if (plane <= 0 || plane >= size[size_t(a)]) continue;  // the grid's outer planes
            bool solid = true;
            for (int32_t k = lo[size_t(c)]; k <= hi[size_t(c)] && solid; ++k)
                for (int32_t j = lo[size_t(b)]; j <= hi[size_t(b)] && solid; ++j) {
                    std::array<int32_t, 3> at;
                    at[size_t(a)] = plane;
                    at[size_t(b)] = j;
                    at[size_t(c)] = k;
                    solid = grid.solid(a, grid.index(at[0], at[1], at[2]));
                }
            if (!solid) continue;
            if (side) {
                box.max[a] -= shrink;
            } else {
                box.min[a] += shrink;
            }
        }
    }
}

}  // namespace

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
                end_short_of_solid_faces(grid, {x, y, z}, {x1, y1, z1}, box);
                boxes[size_t(id)].push_back(box);
            }
    add_outside(grid, basins, boxes);
    return boxes;
}

}  // namespace glint
