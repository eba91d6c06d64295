// Portals over the openings between zones (zone_steps.h).
#include <algorithm>
#include <array>
#include <tuple>

#include "visibility/zone_steps.h"

namespace glint {

namespace {

// An open face between cells of two zones: `cell` the one on its high side along `axis`.
struct Contact {
    uint64_t pair;  // lower zone << 32 | higher zone
    int axis;
    std::array<int32_t, 3> cell;
};

uint64_t pair_of(int32_t a, int32_t b) {
    return uint64_t(uint32_t(std::min(a, b))) << 32 | uint32_t(std::max(a, b));
}

std::vector<Contact> find_contacts(const ZoneGrid& grid, const std::vector<int32_t>& zone) {
    std::vector<Contact> contacts;
    const auto& size = grid.size();
    for (int32_t z = 0; z < size[2]; ++z)
        for (int32_t y = 0; y < size[1]; ++y)
            for (int32_t x = 0; x < size[0]; ++x) {
                const int64_t c = grid.index(x, y, z);
                const int32_t here = zone[size_t(c)];
                if (here == kInsideSolid) continue;
                const std::array<int32_t, 3> at{x, y, z};
                for (int a = 0; a < 3; ++a) {
                    if (at[size_t(a)] == 0 || grid.solid(a, c)) continue;
                    const int32_t below = zone[size_t(c - grid.stride(a))];
                    if (below == kInsideSolid || below == here) continue;
                    contacts.push_back({pair_of(here, below), a, at});
                }
            }
    return contacts;
}

}  // namespace

std::vector<Portal> place_portals(const ZoneGrid& grid, const Basins& basins) {
    const std::vector<int32_t>& zone = basins.zone;
    // One portal per plane that open faces between two zones lie in: the rectangle over them,
    // a quarter cell wider on every side. Contacts sort by pair, then by axis and plane.
    std::vector<Contact> contacts = find_contacts(grid, zone);
    std::stable_sort(contacts.begin(), contacts.end(), [](const Contact& l, const Contact& r) {
        return std::tie(l.pair, l.axis, l.cell[size_t(l.axis)]) <
               std::tie(r.pair, r.axis, r.cell[size_t(r.axis)]);
    });
    std::vector<Portal> portals;
    for (size_t i = 0; i < contacts.size();) {
        const int a = contacts[i].axis, b = (a + 1) % 3, c = (a + 2) % 3;
        size_t j = i;
        std::array<int32_t, 3> lo = contacts[i].cell, hi = contacts[i].cell;
        while (j < contacts.size() && contacts[j].pair == contacts[i].pair &&
               contacts[j].axis == a &&
               contacts[j].cell[size_t(a)] == contacts[i].cell[size_t(a)]) {
            for (int k = 0; k < 3; ++k) {
                lo[size_t(k)] = std::min(lo[size_t(k)], contacts[j].cell[size_t(k)]);
                hi[size_t(k)] = std::max(hi[size_t(k)], contacts[j].cell[size_t(k)]);
            }
            ++j;
        }
        const double pad = 0.25 * grid.cell(), at = grid.plane(a, lo[size_t(a)]);
        const double b0 = grid.plane(b, lo[size_t(b)]) - pad,
                     b1 = grid.plane(b, hi[size_t(b)] + 1) + pad;
        const double c0 = grid.plane(c, lo[size_t(c)]) - pad,
                     c1 = grid.plane(c, hi[size_t(c)] + 1) + pad;
        Portal portal;
        for (auto [u, v] : {std::pair{b0, c0}, {b1, c0}, {b1, c1}, {b0, c1}}) {
            Vec3 p;
            p[a] = float(at);
            p[b] = float(u);
            p[c] = float(v);
            portal.vertices.push_back(p);
        }
        portal.zones[0] = int32_t(contacts[i].pair >> 32);
        portal.zones[1] = int32_t(contacts[i].pair & 0xffffffffu);
        portal.name = "portal " + std::to_string(portals.size());
        portals.push_back(std::move(portal));
        i = j;
    }
    return portals;
}

}  // namespace glint
