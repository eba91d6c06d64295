#include "accel/instance_intersect.h"

#include "accel/intersect.h"

#include <cstring>

namespace glint {

namespace {

// What the material's coverage is read with at a hit: a mesh's interpolated texture
// coordinates and vertex colour, an analytic shape's own parameters.
SurfaceCoordinates hit_coordinates(const Scene& scene, const Instance& inst, const ShapeHit& hit) {
    SurfaceCoordinates at;
    at.uv[0] = hit.uv;
    if (inst.kind != ShapeKind::kMesh) return at;
    const TriangleMesh& mesh = scene.meshes[inst.shape];
    const uint32_t* idx = &mesh.indices[3 * size_t(hit.primitive)];
    const float b1 = hit.uv.x, b2 = hit.uv.y, b0 = 1.0f - b1 - b2;
    auto interpolate = [&](const auto& values) {
        return b0 * values[idx[0]] + b1 * values[idx[1]] + b2 * values[idx[2]];
    };
    at.uv[0] = mesh.uvs.empty() ? Vec2(0.0f) : interpolate(mesh.uvs);
    if (!mesh.uvs1.empty()) at.uv[1] = interpolate(mesh.uvs1);
    if (!mesh.colors.empty()) at.color = interpolate(mesh.colors);
    return at;
}

// A number in [0, 1) fixed by the ray and the primitive.
float stochastic_threshold(const Ray& ray, uint32_t primitive) {
    uint32_t h = 0x9E3779B9u ^ primitive;
    auto mix = [&](float f) {
        uint32_t bits;
        std::memcpy(&bits, &f, sizeof bits);
        h ^= bits + 0x9E3779B9u + (h << 6) + (h >> 2);
        h *= 0x85EBCA6Bu;
        h ^= h >> 13;
    };
    for (int k = 0; k < 3; ++k) {
        mix(ray.origin[k]);
        mix(ray.direction[k]);
    }
    return float(h >> 8) * 0x1p-24f;
}

}  // namespace

bool material_filters_hits(const Material& m) {
    return m.ray_culls_back_faces() || m.alpha_mode != AlphaMode::kOpaque;
}

bool accepts_hit(const Scene& scene, const Instance& inst, const Ray& object_ray,
                 const ShapeHit& hit) {
    const Material& m = scene.materials[size_t(scene.material_of(inst, hit.primitive))];
    if (m.ray_culls_back_faces() && !(glm::dot(object_ray.direction, hit.geometric_normal) < 0.0f))
        return false;
    if (m.alpha_mode == AlphaMode::kOpaque) return true;
    const SurfaceCoordinates at = hit_coordinates(scene, inst, hit);
    const float alpha =
        material_texel(m.base_color_map, scene.textures, at, Vec4(1.0f)).w * at.color.w;
    const float covered = coverage(m, alpha);
    if (covered >= 1.0f) return true;
    if (covered <= 0.0f) return false;
    return stochastic_threshold(object_ray, hit.primitive) < covered;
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
    return found && accepts_hit(scene, inst, ray, hit);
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
    if (!accepts_hit(scene, inst, ray, candidate)) return false;
    hit = candidate;
    return true;
}

}  // namespace glint
