// The distance field of the zone grid and its zones (zone_steps.h).
#include <algorithm>
#include <array>
#include <cmath>

#include "visibility/zone_steps.h"

namespace glint {

namespace {

constexpr uint8_t kFar = 250;
constexpr double kLeastCore = 1.0;  // m³: smaller cores are pockets, not rooms

// Labels the connected pieces (through open faces) of the unlabelled cells that `take`
// accepts, first_id on, in order of their first cell; two sweeps of union-find over the
// provisional labels, in index order (a flood would wander the grid's memory). Returns each
// piece's cell count.
template <typename Take>
std::vector<uint64_t> label_pieces(const ZoneGrid& grid, std::vector<int32_t>& zone,
                                   int32_t first_id, Take take) {
    std::vector<int32_t> parent;
    auto find = [&](int32_t p) {
        while (parent[size_t(p)] != p) p = parent[size_t(p)] = parent[size_t(parent[size_t(p)])];
        return p;
    };
    const auto& size = grid.size();
    for (int32_t z = 0; z < size[2]; ++z)
        for (int32_t y = 0; y < size[1]; ++y)
            for (int32_t x = 0; x < size[0]; ++x) {
                const int64_t c = grid.index(x, y, z);
                if (zone[size_t(c)] != kInsideSolid || !take(c)) continue;
                int32_t label = -1;
                const std::array<int32_t, 3> at{x, y, z};
                for (int a = 0; a < 3; ++a) {
                    if (at[size_t(a)] == 0 || grid.solid(a, c)) continue;
                    const int32_t q = zone[size_t(c - grid.stride(a))];
                    if (q < first_id) continue;  // not of this labelling
                    const int32_t r = find(q - first_id);
                    if (label < 0) {
                        label = r;
                    } else if (r != label) {
                        parent[size_t(std::max(r, label))] = std::min(r, label);
                        label = std::min(r, label);
                    }
                }
                if (label < 0) {
                    label = int32_t(parent.size());
                    parent.push_back(label);
                }
                zone[size_t(c)] = first_id + label;
            }
    std::vector<int32_t> id(parent.size(), -1);
    std::vector<uint64_t> cells;
    for (int32_t& z : zone) {
        if (z < first_id) continue;
        const int32_t r = find(z - first_id);
        if (id[size_t(r)] < 0) {
            id[size_t(r)] = int32_t(cells.size());
            cells.push_back(0);
        }
        ++cells[size_t(id[size_t(r)])];
        z = first_id + id[size_t(r)];
    }
    return cells;
}

}  // namespace

std::vector<uint8_t> distance_to_solids(const ZoneGrid& grid) {
    const int64_t n = grid.cells();
    std::vector<uint8_t> d(size_t(n), kFar);
    const auto& size = grid.size();
    for (int32_t z = 0; z < size[2]; ++z)
        for (int32_t y = 0; y < size[1]; ++y)
            for (int32_t x = 0; x < size[0]; ++x) {
                const int64_t c = grid.index(x, y, z);
                const std::array<int32_t, 3> at{x, y, z};
                int solid = 0, structural = 0;
                for (int a = 0; a < 3; ++a) {
                    const bool low = at[size_t(a)] > 0, high = at[size_t(a)] + 1 < size[a];
                    const int64_t up = c + grid.stride(a);
                    solid += (low && grid.solid(a, c)) + (high && grid.solid(a, up));
                    structural += (low && grid.structural(a, c)) + (high && grid.structural(a, up));
                }
                if (solid == 6)
                    d[size_t(c)] = 0;
                else if (structural > 0)
                    d[size_t(c)] = 1;
            }
    // Two sweeps of the Manhattan distance; cells inside solids stay 0 and pass distance on as
    // solid-faced cells do (1).
    auto relax = [&](int64_t c, int64_t from) {
        const uint8_t via = uint8_t(std::max<int>(d[size_t(from)], 1) + 1);
        if (d[size_t(c)] > via) d[size_t(c)] = std::min(via, kFar);
    };
    for (int32_t z = 0; z < size[2]; ++z)
        for (int32_t y = 0; y < size[1]; ++y)
            for (int32_t x = 0; x < size[0]; ++x) {
                const int64_t c = grid.index(x, y, z);
                if (x > 0) relax(c, c - 1);
                if (y > 0) relax(c, c - grid.stride(1));
                if (z > 0) relax(c, c - grid.stride(2));
            }
    for (int32_t z = size[2] - 1; z >= 0; --z)
        for (int32_t y = size[1] - 1; y >= 0; --y)
            for (int32_t x = size[0] - 1; x >= 0; --x) {
                const int64_t c = grid.index(x, y, z);
                if (x + 1 < size[0]) relax(c, c + 1);
                if (y + 1 < size[1]) relax(c, c + grid.stride(1));
                if (z + 1 < size[2]) relax(c, c + grid.stride(2));
            }
    return d;
}

Basins flood_basins(const ZoneGrid& grid, const std::vector<uint8_t>& depth, uint8_t opening) {
    const int64_t n = grid.cells();
    const auto& size = grid.size();
    Basins result;
    result.zone.assign(size_t(n), kInsideSolid);
    // Calls f(neighbour) for each neighbour of cell c (at xyz) across an open face.
    auto for_open_neighbours_at = [&](int64_t c, const std::array<int32_t, 3>& xyz, auto&& f) {
        for (int a = 0; a < 3; ++a) {
            const int64_t s = grid.stride(a);
            if (xyz[size_t(a)] > 0 && !grid.solid(a, c)) f(c - s);
            if (xyz[size_t(a)] + 1 < size[a] && !grid.solid(a, c + s)) f(c + s);
        }
    };
    auto for_open_neighbours = [&](int64_t c, auto&& f) {
        for_open_neighbours_at(c, grid.coordinates(c), f);
    };
    // The cores: connected cells deeper than any opening, each a zone; a core too small to be
    // a room (a pocket behind a pillar) is left to the growth below.
    const uint64_t least = uint64_t(std::ceil(kLeastCore / std::pow(grid.cell(), 3.0)));
    {
        const std::vector<uint64_t> cells = label_pieces(
            grid, result.zone, 0, [&](int64_t c) { return depth[size_t(c)] > opening; });
        std::vector<int32_t> id(cells.size(), kInsideSolid);
        for (size_t k = 0; k < cells.size(); ++k)
            if (cells[k] >= least) id[k] = result.count++;
        for (int32_t& z : result.zone)
            if (z != kInsideSolid) z = id[size_t(z)];
    }
    result.maxima = size_t(result.count);
    // Grown back into the rest of the empty space deepest first, breadth first within a depth
    // (a cell goes to the first core that reaches it): two rooms meet in their doorway, where
    // the fronts from either side arrive at the same depth.
    std::array<std::vector<uint32_t>, 256> queue;
    std::array<size_t, 256> next{};
    int top = 0;
    auto grow_from = [&](int64_t c) {
        for_open_neighbours(c, [&](int64_t q) {
            const uint8_t d = depth[size_t(q)];
            if (result.zone[size_t(q)] != kInsideSolid || d == 0) return;
            result.zone[size_t(q)] = result.zone[size_t(c)];
            queue[d].push_back(uint32_t(q));
            top = std::max(top, int(d));
        });
    };
    // The cores' surface cells first (growing from a cell while still sweeping would carry a
    // label along the sweep).
    std::vector<uint32_t> members;
    for (int32_t z = 0; z < size[2]; ++z)
        for (int32_t y = 0; y < size[1]; ++y)
            for (int32_t x = 0; x < size[0]; ++x) {
                const int64_t c = grid.index(x, y, z);
                if (result.zone[size_t(c)] == kInsideSolid) continue;
                bool surface = false;
                for_open_neighbours_at(c, {x, y, z}, [&](int64_t q) {
                    surface =
                        surface || (result.zone[size_t(q)] == kInsideSolid && depth[size_t(q)] > 0);
                });
                if (surface) members.push_back(uint32_t(c));
            }
    for (uint32_t c : members) grow_from(c);
    while (top > 0) {
        if (next[size_t(top)] == queue[size_t(top)].size()) {
            queue[size_t(top)].clear();
            queue[size_t(top)].shrink_to_fit();
            next[size_t(top--)] = 0;
            continue;
        }
        grow_from(queue[size_t(top)][next[size_t(top)]++]);
    }
    // Empty space no core reaches (narrow everywhere): a zone of its own per piece.
    result.count += int32_t(label_pieces(grid, result.zone, result.count, [&](int64_t c) {
                                return depth[size_t(c)] > 0;
                            }).size());
    return result;
}

}  // namespace glint
