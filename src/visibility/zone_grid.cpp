#include "visibility/zone_grid.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>

namespace glint {

ZoneGrid::ZoneGrid(const Bounds3& bounds, double cell) : cell_(cell) {
    for (int a = 0; a < 3; ++a) {
        origin_[a] = int64_t(std::floor(double(bounds.min[a]) / cell)) - 1;
        const int64_t top = int64_t(std::ceil(double(bounds.max[a]) / cell)) + 1;
        size_[a] = int32_t(std::max<int64_t>(1, top - origin_[a]));
    }
    for (auto& faces : solid_) faces.assign(size_t((cells() + 63) / 64), 0);
    for (auto& faces : structural_) faces.assign(size_t((cells() + 63) / 64), 0);
}

uint64_t ZoneGrid::solid_faces() const {
    uint64_t n = 0;
    for (const auto& faces : solid_)
        for (uint64_t word : faces) n += uint64_t(std::popcount(word));
    return n;
}

double zone_cell_size(const Bounds3& bounds, double cell, int64_t max_cells) {
    const DVec3 extent = DVec3(bounds.extent());
    for (;;) {
        const double n = (extent.x / cell + 3) * (extent.y / cell + 3) * (extent.z / cell + 3);
        if (n <= double(max_cells)) return cell;
        cell *= 1.25;
    }
}

bool structural(const Bounds3& world) {
    const Vec3 e = world.extent();
    return (e.x >= kStructural) + (e.y >= kStructural) + (e.z >= kStructural) >= 2;
}

namespace {

bool opaque(const Scene& scene, int32_t m) {
    if (m < 0 || size_t(m) >= scene.materials.size()) return false;
    const Material& material = scene.materials[size_t(m)];
    return material.alpha_mode == AlphaMode::kOpaque && !(material.transmission > 0.0f);
}

// The cells (or planes) of the grid whose index range lies within [lo, hi] along an axis.
struct IndexRange {
    int64_t first, last;  // inclusive; empty when first > last
};

class SolidMarker {
  public:
    explicit SolidMarker(ZoneGrid& grid) : grid_(grid) {}

    // Every face whose square lies within `world` (the solid's world bounds) and whose four
    // corners, each kFaceDepth of a cell either side of it, `inside` accepts.
    void mark_convex(const Bounds3& world, const std::function<bool(const DVec3&)>& inside) {
        const bool structure = structural(world);
        for (int a = 0; a < 3; ++a) {
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            const IndexRange planes = planes_within(a, world, true);
            const IndexRange rows = cells_within(b, world), columns = cells_within(c, world);
            for (int64_t i = planes.first; i <= planes.last; ++i)
                for (int64_t j = rows.first; j <= rows.last; ++j)
                    for (int64_t k = columns.first; k <= columns.last; ++k) {
                        if (!square_inside(a, i, j, k, inside)) continue;
                        std::array<int32_t, 3> cell;
                        cell[size_t(a)] = int32_t(i);
                        cell[size_t(b)] = int32_t(j);
                        cell[size_t(c)] = int32_t(k);
                        grid_.set_solid(a, grid_.index(cell[0], cell[1], cell[2]), structure);
                    }
        }
    }

  private:
    // Plane indices strictly inside (lo, hi) along the axis, or on them when not strict; the
    // outermost plane of the grid (index 0) bounds no face between two cells and is left out.
    IndexRange planes_within(int axis, const Bounds3& world, bool strict) const {
        // Widened by the inset: a face whose inset square is inside may reach past the solid's
        // float bounds (a wall ending at 1.4 is at 1.39999998).
        const double lo = double(world.min[axis]) / grid_.cell() - kFaceInset,
                     hi = double(world.max[axis]) / grid_.cell() + kFaceInset;
        const int64_t offset = int64_t(std::llround(grid_.plane(axis, 0) / grid_.cell()));
        int64_t first = int64_t(strict ? std::floor(lo) + 1 : std::ceil(lo)) - offset;
        int64_t last = int64_t(strict ? std::ceil(hi) - 1 : std::floor(hi)) - offset;
        return {std::max<int64_t>(first, 1), std::min<int64_t>(last, grid_.size()[axis] - 1)};
    }

    IndexRange cells_within(int axis, const Bounds3& world) const {
        IndexRange planes = planes_within(axis, world, false);
        return {std::max<int64_t>(planes.first, 0),
                std::min<int64_t>(planes.last - 1, grid_.size()[axis] - 1)};
    }

    bool square_inside(int a, int64_t i, int64_t j, int64_t k,
                       const std::function<bool(const DVec3&)>& inside) const {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        // Past the float spacing far from the origin too (a seam there is only known to it).
        const double magnitude =
            std::max(std::fabs(grid_.plane(b, j)), std::fabs(grid_.plane(c, k)));
        const double inset = kFaceInset * grid_.cell() + 1e-6 * magnitude;
        for (int corner = 0; corner < 8; ++corner) {
            DVec3 p;
            p[a] = grid_.plane(a, i) + ((corner & 4) ? 1.0 : -1.0) * kFaceDepth * grid_.cell();
            p[b] = (corner & 1) ? grid_.plane(b, j + 1) - inset : grid_.plane(b, j) + inset;
            p[c] = (corner >> 1) ? grid_.plane(c, k + 1) - inset : grid_.plane(c, k) + inset;
            if (!inside(p)) return false;
        }
        return true;
    }

    ZoneGrid& grid_;
};

// The world bounds of an object-space box under a transform.
Bounds3 transformed_bounds(const Transform& t, const Bounds3& local) {
    Bounds3 world;
    for (int i = 0; i < 8; ++i) world.grow(t.point(local.corner(i)));
    return world;
}

// Object space, in double, and a margin inside the surface: points within rounding of it
// count as outside (the renderer's float corners are where the surface is).
struct ObjectSpace {
    glm::dmat4 from_world;
    double margin;

    DVec3 operator()(const DVec3& world) const {
        return DVec3(from_world * glm::dvec4(world, 1.0));
    }
};

ObjectSpace object_space(const Transform& t, const Bounds3& local) {
    const DVec3 extent = DVec3(local.extent()), centre = DVec3(local.center());
    const double magnitude = glm::length(centre) + glm::length(extent);
    // About seven float ulps of the box's magnitude: more would exceed the faces' inset and
    // open every seam on a grid plane far from the origin (a wall ending at x = 216).
    return {glm::dmat4(t.inverse), 4e-7 * magnitude + 1e-7};
}

}  // namespace

size_t mark_closed_mesh_faces(const Scene& scene, const Instance& instance, ZoneGrid& grid);

size_t mark_solid_faces(const Scene& scene, ZoneGrid& grid, Diagnostics& diagnostics) {
    SolidMarker marker(grid);
    size_t solids = 0, open_meshes = 0;
    std::string first_open;
    for (const Instance& inst : scene.instances) {
        if (inst.dynamic) continue;
        if (inst.kind == ShapeKind::kBox && opaque(scene, inst.material)) {
            const Box& box = scene.boxes[inst.shape];
            const Bounds3 local{box.min, box.max};
            const ObjectSpace to_object = object_space(inst.world_from_object, local);
            const DVec3 lo = DVec3(box.min) + to_object.margin,
                        hi = DVec3(box.max) - to_object.margin;
            marker.mark_convex(
                transformed_bounds(inst.world_from_object, local), [&](const DVec3& p) {
                    const DVec3 q = to_object(p);
                    return glm::all(glm::greaterThan(q, lo)) && glm::all(glm::lessThan(q, hi));
                });
            ++solids;
        } else if (inst.kind == ShapeKind::kSphere && opaque(scene, inst.material)) {
            const Sphere& sphere = scene.spheres[inst.shape];
            const Bounds3 local{sphere.center - sphere.radius, sphere.center + sphere.radius};
            const ObjectSpace to_object = object_space(inst.world_from_object, local);
            const double r = double(sphere.radius) - to_object.margin;
            marker.mark_convex(transformed_bounds(inst.world_from_object, local),
                               [&](const DVec3& p) {
                                   return glm::length(to_object(p) - DVec3(sphere.center)) < r;
                               });
            ++solids;
        } else if (inst.kind == ShapeKind::kMesh) {
            if (mark_closed_mesh_faces(scene, inst, grid)) {
                ++solids;
            } else {
                if (open_meshes++ == 0) first_open = inst.name;
            }
        }
    }
    if (open_meshes > 0)
        diagnostics.warn(std::to_string(open_meshes) +
                         " mesh objects are not closed or not opaque and do not count as solid "
                         "(openings they close are not found), the first '" +
                         first_open + "'");
    return solids;
}

}  // namespace glint
