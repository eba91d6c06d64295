#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "core/transform.h"
#include "scene/camera.h"
#include "scene/fog_settings.h"
#include "scene/light.h"
#include "scene/material.h"
#include "scene/mesh.h"
#include "scene/render_settings.h"
#include "scene/shapes.h"
#include "scene/texture.h"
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
    FogSettings fog;
    VisibilityLevel level;  // zones, portals and anti-portals, for culling large levels

    Camera camera;
    bool has_camera = false;
    RenderSettings settings;

    Scene();

    int32_t add_material(Material m);
    uint32_t add_polygon(const std::vector<Vec3>& vertices);  // computes the normal
    SceneCounts counts() const;
    // World bounds of every finite object; infinite planes are left out.
    Bounds3 finite_bounds() const;
    Bounds3 object_bounds(const Instance& instance) const;  // object space
};

}  // namespace glint
