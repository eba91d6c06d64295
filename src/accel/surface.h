#pragma once

#include "accel/hit.h"
#include "accel/shape_hit.h"
#include "core/ray.h"
#include "scene/scene.h"

namespace glint {

// Completes an object-space hit on scene.instances[instance] into a world-space Hit: position,
// unit normals (vertex normals interpolated for meshes that have them), texture coordinates,
// facing and material. Shared by every accelerator, so that they report hits alike.
Hit make_world_hit(const Scene& scene, uint32_t instance, const Ray& world_ray,
                   const ShapeHit& shape_hit);

}  // namespace glint
