#include "accel/brute_force.h"

#include "accel/instance_intersect.h"
#include "accel/surface.h"

namespace glint {

namespace {

bool intersect_instance(const Scene& scene, const Instance& inst, const Ray& object_ray,
                        ShapeHit& hit) {
    if (inst.kind != ShapeKind::kMesh) return intersect_analytic(scene, inst, object_ray, hit);
    Ray r = object_ray;
    bool found = false;
    const uint32_t triangles = uint32_t(scene.meshes[inst.shape].triangle_count());
    for (uint32_t tri = 0; tri < triangles; ++tri)
        if (intersect_mesh_triangle(scene, inst, r, tri, hit)) {
            r.t_max = hit.t;
            found = true;
        }
    return found;
}

}  // namespace

bool BruteForceIntersector::intersect(const Ray& ray, Hit& hit) const {
    Ray world_ray = ray;
    bool found = false;
    for (uint32_t i = 0; i < scene_.instances.size(); ++i) {
        const Instance& inst = scene_.instances[i];
        ShapeHit shape_hit;
        if (!intersect_instance(scene_, inst, to_object_space(inst, world_ray), shape_hit))
            continue;
        hit = make_world_hit(scene_, i, world_ray, shape_hit);
        world_ray.t_max = hit.t;
        found = true;
    }
    return found;
}

bool BruteForceIntersector::occluded(const Ray& ray) const {
    for (const Instance& inst : scene_.instances) {
        ShapeHit shape_hit;
        if (intersect_instance(scene_, inst, to_object_space(inst, ray), shape_hit)) return true;
    }
    return false;
}

}  // namespace glint
