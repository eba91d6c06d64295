// The distance field of the zone grid and its zones (zone_steps.h).
#include <algorithm>
#include <array>
#include <cmath>

#include "visibility/zone_steps.h"

namespace glint {

namespace {

constexpr uint8_t kFar = 250;
constexpr double kLeastCore = 1.0;  // m³: smaller cores are pockets, not rooms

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
    // Calls f(neighbour) for each neighbour of c across an open face.
    auto for_open_neighbours = [&](int64_t c, auto&& f) {
        const std::array<int32_t, 3> xyz = grid.coordinates(c);
        for (int a = 0; a < 3; ++a) {
            const int64_t s = grid.stride(a);
            if (xyz[size_t(a)] > 0 && !grid.solid(a, c)) f(c - s);
            if (xyz[size_t(a)] + 1 < size[a] && !grid.solid(a, c + s)) f(c + s);
        }
    };
    // The cores: connected cells deeper than any opening, each a zone; a core too small to be
    // a room (a pocket behind a pillar) is left to the growth below.
    constexpr int32_t kPocket = -2;
    const size_t least = size_t(std::ceil(kLeastCore / std::pow(grid.cell(), 3.0)));
    std::vector<uint32_t> members;
    auto flood = [&](int64_t seed, bool (*accept)(uint8_t, uint8_t), uint8_t limit) {
        const int32_t id = result.count++;
        result.zone[size_t(seed)] = id;
        members.assign(1, uint32_t(seed));
        for (size_t m = 0; m < members.size(); ++m)
            for_open_neighbours(members[m], [&](int64_t q) {
                if (result.zone[size_t(q)] == kInsideSolid && accept(depth[size_t(q)], limit)) {
                    result.zone[size_t(q)] = id;
                    members.push_back(uint32_t(q));
                }
            });
    };
    auto deeper = [](uint8_t d, uint8_t limit) { return d > limit; };
    for (int64_t c = 0; c < n; ++c)
        if (result.zone[size_t(c)] == kInsideSolid && depth[size_t(c)] > opening) {
            flood(c, deeper, opening);
            if (members.size() >= least) continue;
            for (uint32_t m : members) result.zone[m] = kPocket;
            --result.count;
        }
    for (int32_t& z : result.zone)
        if (z == kPocket) z = kInsideSolid;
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
    members.clear();
    for (int64_t c = 0; c < n; ++c) {
        if (result.zone[size_t(c)] == kInsideSolid) continue;
        bool surface = false;
        for_open_neighbours(c, [&](int64_t q) {
            surface = surface || (result.zone[size_t(q)] == kInsideSolid && depth[size_t(q)] > 0);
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
    auto any = [](uint8_t d, uint8_t) { return d > 0; };
    for (int64_t c = 0; c < n; ++c)
        if (result.zone[size_t(c)] == kInsideSolid && depth[size_t(c)] > 0) flood(c, any, 0);
    return result;
}

}  // namespace glint
