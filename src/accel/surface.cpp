#include "accel/surface.h"

#include "accel/instance_intersect.h"

namespace glint {

namespace {

// The hit point recomputed from the surface itself in object space rather than as o + t·d, whose
// error grows with t: the ray-offset rule assumes a point within a few ulps of the surface.
Vec3 object_space_position(const Scene& scene, const Instance& inst, const Ray& object_ray,
                           const ShapeHit& sh) {
    Vec3 p = object_ray.at(sh.t);
    switch (inst.kind) {
        case ShapeKind::kMesh: {
            const TriangleMesh& mesh = scene.meshes[inst.shape];
            const uint32_t* idx = &mesh.indices[3 * size_t(sh.primitive)];
            float b1 = sh.uv.x, b2 = sh.uv.y, b0 = 1.0f - b1 - b2;
            return b0 * mesh.positions[idx[0]] + b1 * mesh.positions[idx[1]] +
                   b2 * mesh.positions[idx[2]];
        }
        case ShapeKind::kSphere: {
            const Sphere& s = scene.spheres[inst.shape];
            Vec3 d = p - s.center;
            float len = glm::length(d);
            return len > 0.0f ? s.center + d * (s.radius / len) : p;
        }
        case ShapeKind::kPlane: {
            const Plane& plane = scene.planes[inst.shape];
            return p - glm::dot(p - plane.point, plane.normal) * plane.normal;
        }
        case ShapeKind::kPolygon: {
            const Polygon& poly = scene.polygons[inst.shape];
            Vec3 v0 = scene.polygon_vertices[poly.first_vertex];
            return p - glm::dot(p - v0, poly.normal) * poly.normal;
        }
        case ShapeKind::kBox: {
            const Box& box = scene.boxes[inst.shape];
            int axis = max_axis(glm::abs(sh.geometric_normal));
            p[axis] = sh.geometric_normal[axis] > 0.0f ? box.max[axis] : box.min[axis];
            return p;
        }
    }
    return p;
}

}  // namespace

Hit make_world_hit(const Scene& scene, uint32_t instance, const Ray& world_ray,
                   const ShapeHit& sh) {
    const Instance& inst = scene.instances[instance];
    Hit hit;
    hit.instance = instance;
    hit.material = scene.material_of(inst, sh.primitive);
    hit.t = sh.t;
    Ray object_ray{inst.world_from_object.inverse_point(world_ray.origin),
                   inst.world_from_object.inverse_vector(world_ray.direction), world_ray.t_min,
                   world_ray.t_max};
    hit.position = inst.world_from_object.point(object_space_position(scene, inst, object_ray, sh));
    hit.primitive = sh.primitive;
    hit.surface.uv[0] = sh.uv;
    Vec3 object_shading_normal = sh.geometric_normal;
    Vec4 object_tangent(0.0f);

    if (inst.kind == ShapeKind::kMesh) {
        const TriangleMesh& mesh = scene.meshes[inst.shape];
        const uint32_t* idx = &mesh.indices[3 * sh.primitive];
        float b1 = sh.uv.x, b2 = sh.uv.y, b0 = 1.0f - b1 - b2;
        if (!mesh.normals.empty()) {
            Vec3 n =
                b0 * mesh.normals[idx[0]] + b1 * mesh.normals[idx[1]] + b2 * mesh.normals[idx[2]];
            if (glm::dot(n, n) > 0.0f) object_shading_normal = n;
        }
        auto interpolate = [&](const auto& values) {
            return b0 * values[idx[0]] + b1 * values[idx[1]] + b2 * values[idx[2]];
        };
        if (!mesh.uvs.empty()) hit.surface.uv[0] = interpolate(mesh.uvs);
        if (!mesh.uvs1.empty()) hit.surface.uv[1] = interpolate(mesh.uvs1);
        if (!mesh.colors.empty()) hit.surface.color = interpolate(mesh.colors);
        if (!mesh.tangents.empty()) {
            object_tangent = interpolate(mesh.tangents);
            object_tangent.w = mesh.tangents[idx[0]].w < 0.0f ? -1.0f : 1.0f;
        }
    }

    hit.geometric_normal = glm::normalize(inst.world_from_object.normal(sh.geometric_normal));
    hit.shading_normal = glm::normalize(inst.world_from_object.normal(object_shading_normal));
    hit.front_face = glm::dot(world_ray.direction, hit.geometric_normal) < 0.0f;
    if (object_tangent != Vec4(0.0f)) {
        // A mirroring transform flips the frame's handedness along with the normal's side.
        Vec3 t = inst.world_from_object.vector(Vec3(object_tangent));
        float handedness =
            object_tangent.w * (inst.world_from_object.flips_handedness() ? -1.0f : 1.0f);
        if (glm::dot(t, t) > 0.0f) hit.tangent = Vec4(glm::normalize(t), handedness);
    }
    return hit;
}

}  // namespace glint
