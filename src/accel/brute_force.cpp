#include "accel/brute_force.h"

#include "accel/intersect.h"
#include "accel/surface.h"

namespace glint {

namespace {

int32_t face_material(const Scene& scene, const Instance& inst, uint32_t primitive) {
    if (inst.kind == ShapeKind::kMesh && !inst.override_face_materials) {
        const auto& faces = scene.meshes[inst.shape].face_materials;
        if (!faces.empty() && faces[primitive] >= 0) return faces[primitive];
    }
    return inst.material;
}

// Back faces of one-sided materials are not hits. The sign of d·n is the same in object and
// world space (the normal moves by the inverse transpose), so the test needs no transform.
bool visible_side(const Scene& scene, const Instance& inst, const Ray& object_ray,
                  const ShapeHit& hit) {
    if (!scene.materials[face_material(scene, inst, hit.primitive)].one_sided) return true;
    return glm::dot(object_ray.direction, hit.geometric_normal) < 0.0f;
}

bool intersect_shape(const Scene& scene, const Instance& inst, const Ray& object_ray,
                     ShapeHit& hit) {
    bool found = false;
    switch (inst.kind) {
        case ShapeKind::kSphere:
            found = intersect_sphere(object_ray, scene.spheres[inst.shape], hit);
            break;
        case ShapeKind::kPlane:
            found = intersect_plane(object_ray, scene.planes[inst.shape], hit);
            break;
        case ShapeKind::kBox:
            found = intersect_box(object_ray, scene.boxes[inst.shape], hit);
            break;
        case ShapeKind::kPolygon:
            found = intersect_polygon(object_ray, scene.polygons[inst.shape],
                                      scene.polygon_vertices.data(), hit);
            break;
        case ShapeKind::kMesh: {
            const TriangleMesh& mesh = scene.meshes[inst.shape];
            Ray r = object_ray;
            for (size_t tri = 0; tri < mesh.triangle_count(); ++tri) {
                const uint32_t* idx = &mesh.indices[3 * tri];
                ShapeHit candidate;
                candidate.primitive = uint32_t(tri);
                if (intersect_triangle(r, mesh.positions[idx[0]], mesh.positions[idx[1]],
                                       mesh.positions[idx[2]], candidate) &&
                    visible_side(scene, inst, object_ray, candidate)) {
                    hit = candidate;
                    r.t_max = hit.t;
                    found = true;
                }
            }
            return found;
        }
    }
    return found && visible_side(scene, inst, object_ray, hit);
}

}  // namespace

bool BruteForceIntersector::intersect(const Ray& ray, Hit& hit) const {
    Ray world_ray = ray;
    bool found = false;
    for (uint32_t i = 0; i < scene_.instances.size(); ++i) {
        const Instance& inst = scene_.instances[i];
        // The direction is not renormalised, so t is the same in both spaces.
        Ray object_ray{inst.world_from_object.inverse_point(world_ray.origin),
                       inst.world_from_object.inverse_vector(world_ray.direction), world_ray.t_min,
                       world_ray.t_max};
        ShapeHit shape_hit;
        if (!intersect_shape(scene_, inst, object_ray, shape_hit)) continue;
        hit = make_world_hit(scene_, inst, world_ray, shape_hit);
        hit.material = face_material(scene_, inst, shape_hit.primitive);
        hit.instance = i;
        world_ray.t_max = hit.t;
        found = true;
    }
    return found;
}

}  // namespace glint
