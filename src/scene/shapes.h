#pragma once

#include <cstdint>

#include "core/bounds.h"
#include "core/math.h"

namespace glint {

// The analytic primitives, each in its own object space. An Instance places them in the world.

struct Sphere {
    Vec3 center{0.0f};
    float radius = 1.0f;
};

// The infinite plane through `point` with unit `normal`; the front side is the one the normal
// points to.
struct Plane {
    Vec3 point{0.0f};
    Vec3 normal{0.0f, 1.0f, 0.0f};
};

// A planar polygon of N ≥ 3 vertices, convex or concave, kept whole and hit with the even–odd
// rule. Its vertices are Scene::polygon_vertices[first_vertex, first_vertex + vertex_count),
// counter-clockwise seen from the front, which `normal` points to.
struct Polygon {
    uint32_t first_vertex = 0;
    uint32_t vertex_count = 0;
    Vec3 normal{0.0f, 1.0f, 0.0f};
};

struct Box {
    Vec3 min{-0.5f};
    Vec3 max{0.5f};

    GLINT_HD float center_axis(int axis) const { return 0.5f * (min[axis] + max[axis]); }
};

}  // namespace glint
