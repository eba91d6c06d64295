// Anti-portals from the zone grid's solid faces (zone_steps.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include "visibility/zone_steps.h"

namespace glint {

namespace {

constexpr double kShortestSide = 1.0;  // metres: thinner cross-sections hide little
// Metres: a rectangle held by a larger one in a plane no further adds little to it.
constexpr double kNearPlanes = 1.0;
constexpr int kMostPerPlane = 32;

struct Rectangle {
    int axis;
    int32_t plane;
    int32_t j0, j1, k0, k1;  // cells along the next two axes, inclusive
    int64_t area() const { return int64_t(j1 - j0 + 1) * (k1 - k0 + 1); }
    bool contains(const Rectangle& r) const {
        return j0 <= r.j0 && r.j1 <= j1 && k0 <= r.k0 && r.k1 <= k1;
    }
};

// The largest rectangle of set cells in a mask of nb × nc (the histogram method), area 0 if none.
Rectangle largest_rectangle(const std::vector<uint8_t>& mask, int32_t nb, int32_t nc,
                            std::vector<int32_t>& heights, std::vector<int32_t>& stack) {
    Rectangle best{0, 0, 0, -1, 0, -1};
    heights.assign(size_t(nb), 0);
    for (int32_t k = 0; k < nc; ++k) {
        for (int32_t j = 0; j < nb; ++j)
            heights[size_t(j)] =
                mask[size_t(k) * size_t(nb) + size_t(j)] ? heights[size_t(j)] + 1 : 0;
        stack.clear();
        for (int32_t j = 0; j <= nb; ++j) {
            const int32_t h = j < nb ? heights[size_t(j)] : 0;
            while (!stack.empty() && heights[size_t(stack.back())] >= h) {
                const int32_t top = heights[size_t(stack.back())];
                stack.pop_back();
                const int32_t left = stack.empty() ? 0 : stack.back() + 1;
                const int64_t area = int64_t(top) * (j - left);
                if (top > 0 && area > best.area()) best = {0, 0, left, j - 1, k - top + 1, k};
            }
            stack.push_back(j);
        }
    }
    return best;
}

}  // namespace

std::vector<AntiPortal> find_anti_portals(const ZoneGrid& grid, double min_area) {
    const double h = grid.cell();
    const int64_t least_cells = int64_t(std::ceil(min_area / (h * h)));
    const int32_t least_side = int32_t(std::ceil(kShortestSide / h - 1e-9));
    const int32_t near_planes = int32_t(std::ceil(kNearPlanes / h - 1e-9));
    std::vector<Rectangle> found;
    std::vector<uint8_t> mask;
    std::vector<int32_t> heights, stack;
    const auto& size = grid.size();
    auto face = [&](int a, int32_t p, int32_t j, int32_t k) {
        std::array<int32_t, 3> at;
        at[size_t(a)] = p;
        at[size_t((a + 1) % 3)] = j;
        at[size_t((a + 2) % 3)] = k;
        return grid.index(at[0], at[1], at[2]);
    };
    for (int a = 0; a < 3; ++a) {
        const int32_t nb = size[(a + 1) % 3], nc = size[(a + 2) % 3];
        for (int32_t p = 1; p < size[a]; ++p) {
            // The plane's solid faces, within their bounds.
            int64_t solid = 0;
            int32_t j_lo = nb, j_hi = -1, k_lo = nc, k_hi = -1;
            for (int32_t k = 0; k < nc; ++k)
                for (int32_t j = 0; j < nb; ++j)
                    if (grid.solid(a, face(a, p, j, k))) {
                        ++solid;
                        j_lo = std::min(j_lo, j), j_hi = std::max(j_hi, j);
                        k_lo = std::min(k_lo, k), k_hi = std::max(k_hi, k);
                    }
            if (solid < least_cells) continue;
            const int32_t mb = j_hi - j_lo + 1, mc = k_hi - k_lo + 1;
            mask.assign(size_t(mb) * size_t(mc), 0);
            for (int32_t k = 0; k < mc; ++k)
                for (int32_t j = 0; j < mb; ++j)
                    mask[size_t(k) * size_t(mb) + size_t(j)] =
                        grid.solid(a, face(a, p, j + j_lo, k + k_lo));
            for (int n = 0; n < kMostPerPlane && solid >= least_cells; ++n) {
                Rectangle r = largest_rectangle(mask, mb, mc, heights, stack);
                if (r.area() < least_cells) break;
                for (int32_t k = r.k0; k <= r.k1; ++k)
                    for (int32_t j = r.j0; j <= r.j1; ++j)
                        mask[size_t(k) * size_t(mb) + size_t(j)] = 0;
                solid -= r.area();
                if (r.j1 - r.j0 + 1 < least_side || r.k1 - r.k0 + 1 < least_side) continue;
                r.axis = a;
                r.plane = p;
                r.j0 += j_lo, r.j1 += j_lo, r.k0 += k_lo, r.k1 += k_lo;
                found.push_back(r);
            }
        }
    }
    // A stack of the same rectangle in consecutive planes (a thick solid) keeps its middle one;
    // then, largest first, a rectangle goes where a kept one holds it in a plane nearer than
    // half its shorter side and than kNearPlanes (so the inside of a thick wall is one
    // anti-portal, while a roof and the floor slabs under it, storeys apart, each cover what the
    // others do not).
    std::stable_sort(found.begin(), found.end(), [](const Rectangle& l, const Rectangle& r) {
        return std::tie(l.axis, l.j0, l.j1, l.k0, l.k1, l.plane) <
               std::tie(r.axis, r.j0, r.j1, r.k0, r.k1, r.plane);
    });
    std::vector<Rectangle> middles;
    for (size_t i = 0; i < found.size();) {
        size_t j = i + 1;
        while (j < found.size() && found[j].axis == found[i].axis && found[j].j0 == found[i].j0 &&
               found[j].j1 == found[i].j1 && found[j].k0 == found[i].k0 &&
               found[j].k1 == found[i].k1 && found[j].plane == found[j - 1].plane + 1)
            ++j;
        middles.push_back(found[i + (j - i - 1) / 2]);
        i = j;
    }
    std::stable_sort(middles.begin(), middles.end(),
                     [](const Rectangle& l, const Rectangle& r) { return l.area() > r.area(); });
    std::vector<Rectangle> kept;
    for (const Rectangle& r : middles) {
        const int32_t reach = std::min({(r.j1 - r.j0) / 2, (r.k1 - r.k0) / 2, near_planes});
        bool held = false;
        for (const Rectangle& k : kept)
            held =
                held || (k.axis == r.axis && std::abs(k.plane - r.plane) <= reach && k.contains(r));
        if (!held) kept.push_back(r);
    }
    std::vector<AntiPortal> out;
    for (const Rectangle& r : kept) {
        const int a = r.axis, b = (a + 1) % 3, c = (a + 2) % 3;
        AntiPortal ap;
        ap.name = "anti-portal " + std::to_string(out.size());
        for (auto [j, k] :
             {std::pair{r.j0, r.k0}, {r.j1 + 1, r.k0}, {r.j1 + 1, r.k1 + 1}, {r.j0, r.k1 + 1}}) {
            // A hundredth of a cell in from the faces' edges, more than the rounding to float.
            const double u = grid.plane(b, j), w = grid.plane(c, k);
            const double inset_u = 0.01 * h + 1e-6 * std::fabs(u),
                         inset_w = 0.01 * h + 1e-6 * std::fabs(w);
            Vec3 v;
            v[a] = float(grid.plane(a, r.plane));
            v[b] = float(j == r.j0 ? u + inset_u : u - inset_u);
            v[c] = float(k == r.k0 ? w + inset_w : w - inset_w);
            ap.vertices.push_back(v);
        }
        out.push_back(std::move(ap));
    }
    return out;
}

}  // namespace glint
