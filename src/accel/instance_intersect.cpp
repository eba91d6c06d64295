#include "accel/instance_intersect.h"

#include "accel/intersect.h"

namespace glint {

bool visible_side(const Scene& scene, const Instance& inst, const Ray& object_ray,
                  const ShapeHit& hit) {
    if (!scene.materials[size_t(scene.material_of(inst, hit.primitive))].one_sided) return true;
    return glm::dot(object_ray.direction, hit.geometric_normal) < 0.0f;
}

Ray to_object_space(const Instance& inst, const Ray& r) {
    return Ray{inst.world_from_object.inverse_point(r.origin),
               inst.world_from_object.inverse_vector(r.direction), r.t_min, r.t_max};
}

bool intersect_analytic(const Scene& scene, const Instance& inst, const Ray& ray, ShapeHit& hit) {
    bool found = false;
    switch (inst.kind) {
        case ShapeKind::kSphere:
            found = intersect_sphere(ray, scene.spheres[inst.shape], hit);
            break;
        case ShapeKind::kPlane:
            found = intersect_plane(ray, scene.planes[inst.shape], hit);
            break;
        case ShapeKind::kBox:
            found = intersect_box(ray, scene.boxes[inst.shape], hit);
            break;
        case ShapeKind::kPolygon:
            found = intersect_polygon(ray, scene.polygons[inst.shape],
                                      scene.polygon_vertices.data(), hit);
            break;
        case ShapeKind::kMesh:
            return false;
    }
    return found && visible_side(scene, inst, ray, hit);
}

bool intersect_mesh_triangle(const Scene& scene, const Instance& inst, const Ray& ray,
                             uint32_t triangle, ShapeHit& hit) {
    const TriangleMesh& mesh = scene.meshes[inst.shape];
    const uint32_t* idx = &mesh.indices[3 * size_t(triangle)];
    ShapeHit candidate;
    candidate.primitive = triangle;
    if (!intersect_triangle(ray, mesh.positions[idx[0]], mesh.positions[idx[1]],
                            mesh.positions[idx[2]], candidate))
        return false;
    if (!visible_side(scene, inst, ray, candidate)) return false;
    hit = candidate;
    return true;
}

}  // namespace glint
