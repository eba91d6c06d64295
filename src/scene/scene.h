#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "core/transform.h"
#include "scene/camera.h"
#include "scene/environment.h"
#include "scene/fog_settings.h"
#include "scene/light.h"
#include "scene/material.h"
#include "scene/mesh.h"
#include "scene/shapes.h"
#include "scene/texture.h"
#include "scene/triangulate.h"
#include "scene/visibility_level.h"

namespace glint {

enum class ShapeKind : uint8_t { kMesh, kSphere, kPlane, kPolygon, kBox };

// One object in the world: a shape (by kind and index into the scene's array of that kind)
// placed by an object-to-world transform.
struct Instance {
    std::string name;
    ShapeKind kind = ShapeKind::kMesh;
    uint32_t shape = 0;
    Transform world_from_object;
    // The material of the whole object; for meshes with per-face materials it is used only
    // where a face has none (or everywhere when override_face_materials is set).
    int32_t material = 0;
    bool override_face_materials = false;
    // It moves: visibility culling re-assigns it to zones every frame instead of once.
    bool dynamic = false;
};

struct SceneCounts {
    size_t objects = 0;
    size_t triangles = 0;  // summed over instances, so an instanced mesh counts each time
    size_t polygons = 0;
    size_t spheres = 0;
    size_t planes = 0;
    size_t boxes = 0;
    size_t lights = 0;  // punctual lights; emissive surfaces are counted below
    size_t emissive_materials = 0;
    size_t materials = 0;
    size_t textures = 0;
};

// The in-memory scene every renderer reads. Flat arrays per shape kind, referenced by index,
// so the same data can later be copied to a GPU as it is.
struct Scene {
    std::vector<TriangleMesh> meshes;
    std::vector<Sphere> spheres;
    std::vector<Plane> planes;
    std::vector<Polygon> polygons;
    std::vector<Vec3> polygon_vertices;
    std::vector<Box> boxes;
    std::vector<Instance> instances;

    std::vector<Material> materials;  // materials[0] is the default material
    std::vector<Texture> textures;
    std::vector<Light> lights;
    Color ambient_light{0.0f};  // the classic global ambient colour
    // Linear RGB radiance of rays that leave the scene: a light for the physically based
    // integrators, the clear colour for the others.
    Color background{0.0f};
    Environment environment;  // a map replaces the constant background for rays that leave
    FogSettings fog;
    VisibilityLevel level;  // zones, portals and anti-portals, for culling large levels

    Camera camera;
    bool has_camera = false;

    Scene();

    int32_t add_material(Material m);
    uint32_t add_polygon(const std::vector<Vec3>& vertices);  // computes the normal
    SceneCounts counts() const;
    // The material a primitive (triangle, or 0 for an analytic shape) of an instance shows: the
    // mesh face's own unless the instance overrides it or the face has none.
    int32_t material_of(const Instance& instance, uint32_t primitive) const;
    // Calls f(instance, material, triangle, a, b, c) for every world-space triangle of the meshes
    // (`triangle` the mesh's triangle index) and of the triangulated polygons (`triangle` its
    // index in the triangulation), in instance order; spheres, planes and boxes are left out.
    template <typename F>
    void for_each_world_triangle(F&& f) const;
    // World bounds of every finite object; infinite planes are left out.
    Bounds3 finite_bounds() const;
    Bounds3 object_bounds(const Instance& instance) const;  // object space
};

template <typename F>
void Scene::for_each_world_triangle(F&& f) const {
    for (const Instance& inst : instances) {
        const Transform& t = inst.world_from_object;
        if (inst.kind == ShapeKind::kMesh) {
            const TriangleMesh& mesh = meshes[inst.shape];
            for (uint32_t tri = 0; tri < mesh.triangle_count(); ++tri) {
                const uint32_t* idx = &mesh.indices[3 * size_t(tri)];
                f(inst, material_of(inst, tri), tri, t.point(mesh.positions[idx[0]]),
                  t.point(mesh.positions[idx[1]]), t.point(mesh.positions[idx[2]]));
            }
        } else if (inst.kind == ShapeKind::kPolygon) {
            const Polygon& p = polygons[inst.shape];
            std::vector<Vec3> v(polygon_vertices.begin() + p.first_vertex,
                                polygon_vertices.begin() + p.first_vertex + p.vertex_count);
            std::vector<uint32_t> tris = triangulate_polygon(v, p.normal);
            for (size_t k = 0; k < tris.size(); k += 3)
                f(inst, inst.material, uint32_t(k / 3), t.point(v[tris[k]]),
                  t.point(v[tris[k + 1]]), t.point(v[tris[k + 2]]));
        }
    }
}

}  // namespace glint
