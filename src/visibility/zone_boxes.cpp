// Zones as boxes (zone_steps.h).
#include <algorithm>
#include <array>

#include "visibility/zone_steps.h"

namespace glint {

namespace {

using Cells = std::array<int32_t, 3>;  // a cell's indices

// The zone that alone meets the grid's outer faces (the outdoors), or kInsideSolid.
int32_t outer_zone(const ZoneGrid& grid, const Basins& basins) {
    const auto& size = grid.size();
    int32_t outside = kInsideSolid;
    for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int32_t side : {0, size[a] - 1})
            for (int32_t k = 0; k < size[c]; ++k)
                for (int32_t j = 0; j < size[b]; ++j) {
                    Cells at;
                    at[size_t(a)] = side;
                    at[size_t(b)] = j;
                    at[size_t(c)] = k;
                    const int32_t z = basins.zone[size_t(grid.index(at[0], at[1], at[2]))];
                    if (z == kInsideSolid) continue;
                    if (outside == kInsideSolid) outside = z;
                    if (z != outside) return kInsideSolid;
                }
    }
    return outside;
}

// What lies outside the grid is empty space, seen into only through the grid's outer faces:
// when the cells on those faces all belong to one zone (the outdoors), the space outside is
// that zone's too, out to four times the grid's size, so that an eye above or below the level
// is in a zone rather than in none (which would show everything).
void add_outside(const ZoneGrid& grid, std::vector<Bounds3>& boxes) {
    const auto& size = grid.size();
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
        boxes.push_back(low);
        boxes.push_back(high);
    }
}

// How the faces on one side of a box lie: all solid, none, or some.
enum class Side { kOpen, kSolid, kMixed };

// The faces of the grid plane `plane` along `a` over cells lo … hi of the other two axes.
Side side_faces(const ZoneGrid& grid, int a, int32_t plane, const Cells& lo, const Cells& hi) {
    if (plane <= 0 || plane >= grid.size()[size_t(a)]) return Side::kOpen;  // the grid's outside
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    bool any = false, all = true;
    for (int32_t k = lo[size_t(c)]; k <= hi[size_t(c)]; ++k)
        for (int32_t j = lo[size_t(b)]; j <= hi[size_t(b)]; ++j) {
            Cells at;
            at[size_t(a)] = plane;
            at[size_t(b)] = j;
            at[size_t(c)] = k;
            const bool solid = grid.solid(a, grid.index(at[0], at[1], at[2]));
            any |= solid;
            all &= solid;
            if (any && !all) return Side::kMixed;
        }
    return all ? Side::kSolid : Side::kOpen;
}

// The box of cells lo … hi in world space; a side that lies wholly on solid faces (the mid-plane
// of an outer wall) ends half the faces' depth of matter short of them (zone_grid.h), inside
// the box: an object that only touches it from inside the solids — an inner wall's end in an
// outer wall — is not the zone's, while one that reaches into the box still is.
Bounds3 box_of(const ZoneGrid& grid, const Cells& lo, const Cells& hi) {
    Bounds3 box;
    box.grow(Vec3(float(grid.plane(0, lo[0])), float(grid.plane(1, lo[1])),
                  float(grid.plane(2, lo[2]))));
    box.grow(Vec3(float(grid.plane(0, hi[0] + 1)), float(grid.plane(1, hi[1] + 1)),
                  float(grid.plane(2, hi[2] + 1))));
    const float shrink = float(0.5 * kFaceDepth * grid.cell());
    for (int a = 0; a < 3; ++a) {
        if (side_faces(grid, a, lo[size_t(a)], lo, hi) == Side::kSolid) box.min[a] += shrink;
        if (side_faces(grid, a, hi[size_t(a)] + 1, lo, hi) == Side::kSolid) box.max[a] -= shrink;
    }
    return box;
}

// How many times a box of the outdoors is split, at most, along one branch.
constexpr int kMostSplits = 16;

// The outdoors sees every object's outside, so its boxes are split until each side lies wholly
// on solid faces or wholly off them (where a facade meets open air above the roofs or past the
// corners), and every side on a facade can end short of it. Rooms are seen into through
// portals and keep their boxes whole.
void split_outdoor_box(const ZoneGrid& grid, const Cells& lo, const Cells& hi, int splits,
                       std::vector<Bounds3>& boxes) {
    for (int a = 0; a < 3 && splits < kMostSplits; ++a)
        for (int32_t plane : {lo[size_t(a)], hi[size_t(a)] + 1}) {
            if (side_faces(grid, a, plane, lo, hi) != Side::kMixed) continue;
            // Split across the side where its faces change, along either axis in it, or in
            // half where every row and column of it is mixed.
            for (int d : {(a + 1) % 3, (a + 2) % 3}) {
                Cells row_lo = lo, row_hi = hi;
                row_hi[size_t(d)] = row_lo[size_t(d)];
                Side previous = side_faces(grid, a, plane, row_lo, row_hi);
                for (int32_t at = lo[size_t(d)] + 1; at <= hi[size_t(d)]; ++at) {
                    row_lo[size_t(d)] = row_hi[size_t(d)] = at;
                    const Side here = side_faces(grid, a, plane, row_lo, row_hi);
                    if (here == previous) continue;
                    Cells first_hi = hi, second_lo = lo;
                    first_hi[size_t(d)] = at - 1;
                    second_lo[size_t(d)] = at;
                    split_outdoor_box(grid, lo, first_hi, splits + 1, boxes);
                    split_outdoor_box(grid, second_lo, hi, splits + 1, boxes);
                    return;
                }
            }
            const int d =
                hi[size_t((a + 1) % 3)] > lo[size_t((a + 1) % 3)] ? (a + 1) % 3 : (a + 2) % 3;
            if (hi[size_t(d)] == lo[size_t(d)]) continue;  // one face: never mixed
            Cells first_hi = hi, second_lo = lo;
            first_hi[size_t(d)] = (lo[size_t(d)] + hi[size_t(d)]) / 2;
            second_lo[size_t(d)] = first_hi[size_t(d)] + 1;
            split_outdoor_box(grid, lo, first_hi, splits + 1, boxes);
            split_outdoor_box(grid, second_lo, hi, splits + 1, boxes);
            return;
        }
    boxes.push_back(box_of(grid, lo, hi));
}

}  // namespace

std::vector<std::vector<Bounds3>> zone_boxes(const ZoneGrid& grid, const Basins& basins) {
    const std::vector<int32_t>& zone = basins.zone;
    std::vector<std::vector<Bounds3>> boxes(size_t(basins.count));
    const int32_t outdoors = outer_zone(grid, basins);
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
                if (id == outdoors) {
                    split_outdoor_box(grid, {x, y, z}, {x1, y1, z1}, 0, boxes[size_t(id)]);
                } else {
                    boxes[size_t(id)].push_back(box_of(grid, {x, y, z}, {x1, y1, z1}));
                }
            }
    if (outdoors != kInsideSolid) add_outside(grid, boxes[size_t(outdoors)]);
    return boxes;
}

}  // namespace glint
