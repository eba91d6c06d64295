// Closed triangle meshes as solids for the zone grid (zone_grid.h): a face is inside when the
// ray along its normal through its centre crosses the mesh an odd number of times before it,
// and no triangle's bounds come within kFaceDepth of a cell of it.
#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "visibility/zone_grid.h"

namespace glint {

namespace {

bool opaque_mesh(const Scene& scene, const Instance& inst) {
    auto opaque = [&](int32_t m) {
        if (m < 0 || size_t(m) >= scene.materials.size()) return false;
        const Material& material = scene.materials[size_t(m)];
        return material.alpha_mode == AlphaMode::kOpaque && !(material.transmission > 0.0f);
    };
    const TriangleMesh& mesh = scene.meshes[inst.shape];
    if (inst.override_face_materials || mesh.face_materials.empty()) return opaque(inst.material);
    return std::all_of(mesh.face_materials.begin(), mesh.face_materials.end(),
                       [&](int32_t m) { return opaque(m < 0 ? inst.material : m); });
}

// Closed as a mod-2 cycle: every edge, between corners welded by position, is used an even
// number of times — what makes the parity of a ray's crossings mean inside.
bool closed(const TriangleMesh& mesh) {
    if (mesh.triangle_count() == 0) return false;
    std::map<std::array<float, 3>, uint32_t> ids;
    std::vector<uint32_t> welded(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vec3 p = mesh.positions[i];
        welded[i] =
            ids.emplace(std::array<float, 3>{p.x, p.y, p.z}, uint32_t(ids.size())).first->second;
    }
    std::unordered_map<uint64_t, uint32_t> uses;
    for (size_t t = 0; t < mesh.triangle_count(); ++t)
        for (int k = 0; k < 3; ++k) {
            uint64_t a = welded[mesh.indices[3 * t + size_t(k)]],
                     b = welded[mesh.indices[3 * t + size_t((k + 1) % 3)]];
            if (a == b) continue;
            ++uses[std::min(a, b) << 32 | std::max(a, b)];
        }
    return std::all_of(uses.begin(), uses.end(), [](const auto& e) { return e.second % 2 == 0; });
}

// Whether the 2D point lies in the counter-clockwise triangle, edges owned by the top-left
// rule so that a point on an edge shared by two triangles on either side counts once.
bool covers(const std::array<glm::dvec2, 3>& v, glm::dvec2 p) {
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 a = v[size_t(k)], b = v[size_t((k + 1) % 3)], e = b - a;
        // Evaluated from the edge's lesser end whichever way it runs, so that the two triangles
        // sharing it get exactly opposite values (rounding cannot put the point in both).
        const bool forward = a.x < b.x || (a.x == b.x && a.y < b.y);
        const glm::dvec2 from = forward ? a : b, along = forward ? e : -e;
        const double side = along.x * (p.y - from.y) - along.y * (p.x - from.x);
        const double w = forward ? side : -side;
        if (w < 0.0) return false;
        if (w == 0.0 && !(e.y < 0.0 || (e.y == 0.0 && e.x > 0.0))) return false;
    }
    return true;
}

}  // namespace

size_t mark_closed_mesh_faces(const Scene& scene, const Instance& inst, ZoneGrid& grid) {
    const TriangleMesh& mesh = scene.meshes[inst.shape];
    if (!opaque_mesh(scene, inst) || !closed(mesh)) return 0;
    std::vector<std::array<DVec3, 3>> triangles(mesh.triangle_count());
    Bounds3 bounds;
    for (size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const Vec3 p =
                inst.world_from_object.point(mesh.positions[mesh.indices[3 * t + size_t(k)]]);
            triangles[t][size_t(k)] = DVec3(p);
            bounds.grow(p);
        }
    const bool structure = structural(bounds);
    const double h = grid.cell(), slack = 1e-6 * (glm::length(DVec3(bounds.max)) + h);
    const double depth = kFaceDepth * h;  // matter beyond a solid face, either side
    // Cell index ranges over the mesh's bounds, per axis.
    std::array<int64_t, 3> first, count;
    for (int a = 0; a < 3; ++a) {
        const double origin = grid.plane(a, 0);
        first[size_t(a)] = std::max<int64_t>(0, int64_t(std::floor((bounds.min[a] - origin) / h)));
        const int64_t last = std::min<int64_t>(grid.size()[a] - 1,
                                               int64_t(std::floor((bounds.max[a] - origin) / h)));
        count[size_t(a)] = std::max<int64_t>(0, last - first[size_t(a)] + 1);
    }
    for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        const int64_t nb = count[size_t(b)], nc = count[size_t(c)], na = count[size_t(a)] + 1;
        if (nb == 0 || nc == 0) continue;
        std::vector<std::vector<double>> crossings(size_t(nb * nc));
        std::vector<uint8_t> touched(size_t(na * nb * nc), 0);  // planes first[a] … + na - 1
        auto cell_of = [&](int axis, double x) {
            return int64_t(std::floor((x - grid.plane(axis, 0)) / h)) - first[size_t(axis)];
        };
        for (const auto& t : triangles) {
            Bounds3 tb;
            for (const DVec3& p : t) tb.grow(Vec3(p));
            // Faces the triangle's bounds touch: planes within them, cells overlapping them.
            const int64_t i0 = std::max<int64_t>(0, cell_of(a, tb.min[a] - slack - depth) + 1),
                          i1 = std::min<int64_t>(na - 1, cell_of(a, tb.max[a] + slack + depth));
            const double reach = slack - kFaceInset * h;  // the faces' squares are inset
            const int64_t j0 = std::max<int64_t>(0, cell_of(b, tb.min[b] - reach)),
                          j1 = std::min<int64_t>(nb - 1, cell_of(b, tb.max[b] + reach));
            const int64_t k0 = std::max<int64_t>(0, cell_of(c, tb.min[c] - reach)),
                          k1 = std::min<int64_t>(nc - 1, cell_of(c, tb.max[c] + reach));
            for (int64_t i = i0; i <= i1; ++i)
                for (int64_t k = k0; k <= k1; ++k)
                    for (int64_t j = j0; j <= j1; ++j) touched[size_t((i * nc + k) * nb + j)] = 1;
            // Crossings of the rows through the face centres.
            std::array<glm::dvec2, 3> v;
            for (int k = 0; k < 3; ++k) v[size_t(k)] = {t[size_t(k)][b], t[size_t(k)][c]};
            const double area =
                (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
            if (area == 0.0) continue;
            if (area < 0.0) std::swap(v[1], v[2]);
            const DVec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
            for (int64_t k = k0; k <= k1; ++k)
                for (int64_t j = j0; j <= j1; ++j) {
                    const glm::dvec2 centre{grid.plane(b, first[size_t(b)] + j) + 0.5 * h,
                                            grid.plane(c, first[size_t(c)] + k) + 0.5 * h};
                    if (!covers(v, centre)) continue;
                    const double x =
                        t[0][a] -
                        (n[b] * (centre.x - t[0][b]) + n[c] * (centre.y - t[0][c])) / n[a];
                    crossings[size_t(k * nb + j)].push_back(x);
                }
        }
        for (int64_t k = 0; k < nc; ++k)
            for (int64_t j = 0; j < nb; ++j) {
                std::vector<double>& row = crossings[size_t(k * nb + j)];
                if (row.size() % 2) continue;  // rounding broke the parity: not known inside
                std::sort(row.begin(), row.end());
                for (size_t m = 0; m + 1 < row.size(); m += 2)
                    for (int64_t i = std::max<int64_t>(0, cell_of(a, row[m]) + 1);
                         i < na && grid.plane(a, first[size_t(a)] + i) < row[m + 1] - slack - depth;
                         ++i) {
                        if (grid.plane(a, first[size_t(a)] + i) <= row[m] + slack + depth) continue;
                        if (touched[size_t((i * nc + k) * nb + j)]) continue;
                        std::array<int32_t, 3> cell;
                        cell[size_t(a)] = int32_t(first[size_t(a)] + i);
                        cell[size_t(b)] = int32_t(first[size_t(b)] + j);
                        cell[size_t(c)] = int32_t(first[size_t(c)] + k);
                        if (cell[size_t(a)] < 1) continue;
                        grid.set_solid(a, grid.index(cell[0], cell[1], cell[2]), structure);
                    }
            }
    }
    return 1;
}

}  // namespace glint
