#pragma once

#include "accel/hit.h"
#include "accel/shape_hit.h"
#include "core/ray.h"
#include "scene/scene.h"

namespace glint {

// Completes an object-space shape hit into a world-space Hit: position, unit normals (vertex
// normals interpolated for meshes that have them), texture coordinates and the facing. The
// material, instance and primitive are the caller's to set. Shared by every accelerator.
Hit make_world_hit(const Scene& scene, const Instance& instance, const Ray& world_ray,
                   const ShapeHit& shape_hit);

}  // namespace glint
