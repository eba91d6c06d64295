#include "accel/surface.h"

namespace glint {

Hit make_world_hit(const Scene& scene, const Instance& inst, const Ray& world_ray,
                   const ShapeHit& sh) {
    Hit hit;
    hit.t = sh.t;
    hit.position = world_ray.at(sh.t);
    hit.primitive = sh.primitive;
    hit.uv = sh.uv;
    Vec3 object_shading_normal = sh.geometric_normal;

    if (inst.kind == ShapeKind::kMesh) {
        const TriangleMesh& mesh = scene.meshes[inst.shape];
        const uint32_t* idx = &mesh.indices[3 * sh.primitive];
        float b1 = sh.uv.x, b2 = sh.uv.y, b0 = 1.0f - b1 - b2;
        if (!mesh.normals.empty()) {
            Vec3 n =
                b0 * mesh.normals[idx[0]] + b1 * mesh.normals[idx[1]] + b2 * mesh.normals[idx[2]];
            if (glm::dot(n, n) > 0.0f) object_shading_normal = n;
        }
        if (!mesh.uvs.empty())
            hit.uv = b0 * mesh.uvs[idx[0]] + b1 * mesh.uvs[idx[1]] + b2 * mesh.uvs[idx[2]];
    }

    hit.geometric_normal = glm::normalize(inst.world_from_object.normal(sh.geometric_normal));
    hit.shading_normal = glm::normalize(inst.world_from_object.normal(object_shading_normal));
    hit.front_face = glm::dot(world_ray.direction, hit.geometric_normal) < 0.0f;
    return hit;
}

}  // namespace glint
