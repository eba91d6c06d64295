#include "accel/bvh_accelerator.h"

#include <tbb/parallel_for.h>

#include "accel/instance_intersect.h"
#include "accel/intersect.h"
#include "accel/surface.h"

namespace glint {

BvhAccelerator::BvhAccelerator(const Scene& scene) : scene_(scene), meshes_(scene.meshes.size()) {
    tbb::parallel_for(size_t(0), scene.meshes.size(), [&](size_t m) {
        const TriangleMesh& mesh = scene.meshes[m];
        std::vector<Bounds3> bounds(mesh.triangle_count());
        for (size_t t = 0; t < bounds.size(); ++t) bounds[t] = mesh.triangle_bounds(t);
        MeshBvh& out = meshes_[m];
        out.bvh = Bvh::build(bounds);
        out.triangles.reserve(bounds.size());
        for (uint32_t t : out.bvh.order) {
            const uint32_t* idx = &mesh.indices[3 * size_t(t)];
            out.triangles.push_back(
                {mesh.positions[idx[0]], mesh.positions[idx[1]], mesh.positions[idx[2]]});
        }
    });

    std::vector<Bounds3> instance_bounds;
    for (uint32_t i = 0; i < scene.instances.size(); ++i) {
        const Instance& inst = scene.instances[i];
        bool culls = material_filters_hits(scene.materials[size_t(inst.material)]);
        if (inst.kind == ShapeKind::kMesh && !inst.override_face_materials)
            for (int32_t m : scene.meshes[inst.shape].face_materials)
                culls |= m >= 0 && material_filters_hits(scene.materials[size_t(m)]);
        instance_culls_back_faces_.push_back(culls);
        instance_is_identity_.push_back(inst.world_from_object.matrix == Mat4(1.0f));
        if (inst.kind == ShapeKind::kPlane) {
            infinite_instances_.push_back(i);
            continue;
        }
        Bounds3 b = inst.world_from_object.apply(scene.object_bounds(inst));
        if (b.empty()) continue;  // an empty mesh
        finite_instances_.push_back(i);
        instance_bounds.push_back(b);
    }
    top_ = Bvh::build(instance_bounds, 1);
}

template <bool kAnyHit>
bool BvhAccelerator::trace_instance(uint32_t index, const Ray& world_ray, ShapeHit& hit) const {
    const Instance& inst = scene_.instances[index];
    // Most instances of loaded files sit where they were modelled: no transform to apply (the
    // result would be the same, bit for bit, for the finite rays integrators trace).
    const Ray ray = instance_is_identity_[index] ? world_ray : to_object_space(inst, world_ray);
    if (inst.kind != ShapeKind::kMesh) return intersect_analytic(scene_, inst, ray, hit);
    const MeshBvh& mesh = meshes_[inst.shape];
    if (mesh.bvh.empty()) return false;
    const bool culls = instance_culls_back_faces_[index];
    bool found = false;
    WatertightRay watertight(ray);
    traverse_bvh(mesh.bvh.nodes.data(), ray, ray.t_max,
                 [&](uint32_t first, uint32_t count, float& t_max) {
                     for (uint32_t i = first; i < first + count; ++i) {
                         const PackedTriangle& tri = mesh.triangles[i];
                         ShapeHit candidate;
                         watertight.t_max = t_max;
                         if (!intersect_triangle(watertight, tri.p0, tri.p1, tri.p2, candidate))
                             continue;
                         candidate.primitive = mesh.bvh.order[i];
                         if (culls && !accepts_hit(scene_, inst, ray, candidate)) continue;
                         hit = candidate;
                         t_max = candidate.t;
                         found = true;
                         if (kAnyHit) return true;
                     }
                     return false;
                 });
    return found;
}

template <bool kAnyHit>
bool BvhAccelerator::trace(const Ray& world_ray, ShapeHit& hit, uint32_t& instance) const {
    Ray ray = world_ray;
    bool found = false;
    for (uint32_t index : infinite_instances_) {
        ShapeHit candidate;
        if (!trace_instance<kAnyHit>(index, ray, candidate)) continue;
        if (kAnyHit) return true;
        hit = candidate;
        instance = index;
        ray.t_max = candidate.t;
        found = true;
    }
    if (top_.empty()) return found;
    traverse_bvh(top_.nodes.data(), ray, ray.t_max,
                 [&](uint32_t first, uint32_t count, float& t_max) {
                     for (uint32_t i = first; i < first + count; ++i) {
                         uint32_t index = finite_instances_[top_.order[i]];
                         ShapeHit candidate;
                         ray.t_max = t_max;
                         if (!trace_instance<kAnyHit>(index, ray, candidate)) continue;
                         found = true;
                         if (kAnyHit) return true;
                         hit = candidate;
                         instance = index;
                         t_max = candidate.t;
                     }
                     return false;
                 });
    return found;
}

bool BvhAccelerator::intersect(const Ray& ray, Hit& hit) const {
    ShapeHit shape_hit;
    uint32_t index = 0;
    if (!trace<false>(ray, shape_hit, index)) return false;
    hit = make_world_hit(scene_, index, ray, shape_hit);
    return true;
}

bool BvhAccelerator::occluded(const Ray& ray) const {
    ShapeHit shape_hit;
    uint32_t index = 0;
    return trace<true>(ray, shape_hit, index);
}

}  // namespace glint
