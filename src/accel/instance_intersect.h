#pragma once

#include "accel/shape_hit.h"
#include "core/ray.h"
#include "scene/scene.h"

namespace glint {

// Pieces every accelerator shares, so that they agree exactly.

// Back faces of one-sided materials are not hits. The sign of d·n is the same in object and
// world space (the normal moves by the inverse transpose), so the test needs no transform.
bool visible_side(const Scene& scene, const Instance& instance, const Ray& object_ray,
                  const ShapeHit& hit);

// The ray in the instance's object space; the direction is not renormalised, so t carries over.
Ray to_object_space(const Instance& instance, const Ray& world_ray);

// Intersects one analytic shape (sphere, plane, polygon, box) of an instance in object space.
bool intersect_analytic(const Scene& scene, const Instance& instance, const Ray& object_ray,
                        ShapeHit& hit);

// Tests one triangle of a mesh instance; on a visible hit fills `hit` and returns true.
bool intersect_mesh_triangle(const Scene& scene, const Instance& instance, const Ray& object_ray,
                             uint32_t triangle, ShapeHit& hit);

}  // namespace glint
