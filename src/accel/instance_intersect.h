#pragma once

#include "accel/shape_hit.h"
#include "core/ray.h"
#include "scene/scene.h"

namespace glint {

// Pieces every accelerator shares, so that they agree exactly.

// Whether some hits on a material do not count (accepts_hit), so that an accelerator must ask.
bool material_filters_hits(const Material& material);

// Whether a hit counts: back faces of one-sided materials that do not refract do not (the sign of
// d·n is the same in object and world space, the normal moving by the inverse transpose, so the
// test needs no transform); nor do points an alpha mask cuts away; a blended surface is hit with a
// chance of its coverage, decided by a hash of the ray and the primitive, so that the same ray
// always meets the same answer and many rays average to the blend.
bool accepts_hit(const Scene& scene, const Instance& instance, const Ray& object_ray,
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
