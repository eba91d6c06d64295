#pragma once

#include <vector>

#include "accel/accelerator.h"
#include "accel/bvh.h"
#include "accel/shape_hit.h"

namespace glint {

// glint's own two-level BVH: one per mesh over its triangles (its corners stored in leaf order),
// one over the finite instances; infinite planes are tested on their own.
class BvhAccelerator : public Accelerator {
  public:
    explicit BvhAccelerator(const Scene& scene);

    bool intersect(const Ray& ray, Hit& hit) const override;
    bool occluded(const Ray& ray) const override;

  private:
    struct PackedTriangle {
        Vec3 p0, p1, p2;
    };
    struct MeshBvh {
        Bvh bvh;
        std::vector<PackedTriangle> triangles;  // in bvh.order
    };

    template <bool kAnyHit>
    bool trace(const Ray& ray, ShapeHit& hit, uint32_t& instance) const;
    template <bool kAnyHit>
    bool trace_instance(uint32_t index, const Ray& world_ray, ShapeHit& hit) const;

    const Scene& scene_;
    std::vector<MeshBvh> meshes_;
    std::vector<bool> instance_culls_back_faces_;  // some hits on the instance may not count
    std::vector<bool> instance_is_identity_;       // world_from_object is the identity
    Bvh top_;
    std::vector<uint32_t> finite_instances_;    // top_.order refers to these
    std::vector<uint32_t> infinite_instances_;  // planes
};

}  // namespace glint
