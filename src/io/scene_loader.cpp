#include "io/scene_loader.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "io/default_scene.h"
#include "io/environment_map.h"
#include "io/gltf_loader.h"
#include "io/json_scene_loader.h"
#include "io/obj_loader.h"
#include "io/pbrt_loader.h"
#include "io/ply_loader.h"

namespace glint {

namespace {

// The direction from the centre to look from. A room or a Cornell box, wound to be seen from
// inside and open on one side, is seen through its opening: the horizontal side (+z, −z, +x or
// −x) that the surfaces' summed vector area (Σ area × front normal) points to most. A closed
// surface sums to zero; it is seen from a three-quarter view above, 45° round from glTF's front
// (+z) towards +x and 30° up, so a box shows three faces, not one square.
Vec3 viewing_direction(const Scene& scene) {
    glm::dvec3 sum(0.0);
    double total = 0.0;
    auto add = [&](Vec3 a, Vec3 b, Vec3 c) {
        glm::dvec3 area_normal = 0.5 * glm::cross(glm::dvec3(b - a), glm::dvec3(c - a));
        sum += area_normal;
        total += glm::length(area_normal);
    };
    for (const Instance& inst : scene.instances) {
        const Transform& t = inst.world_from_object;
        if (inst.kind == ShapeKind::kMesh) {
            const TriangleMesh& mesh = scene.meshes[inst.shape];
            for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
                add(t.point(mesh.positions[mesh.indices[i]]),
                    t.point(mesh.positions[mesh.indices[i + 1]]),
                    t.point(mesh.positions[mesh.indices[i + 2]]));
        } else if (inst.kind == ShapeKind::kPolygon) {
            const Polygon& p = scene.polygons[inst.shape];
            Vec3 first = t.point(scene.polygon_vertices[p.first_vertex]);
            for (uint32_t k = 1; k + 1 < p.vertex_count; ++k)
                add(first, t.point(scene.polygon_vertices[p.first_vertex + k]),
                    t.point(scene.polygon_vertices[p.first_vertex + k + 1]));
        }
    }
    const Vec3 sides[] = {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(-1, 0, 0)};
    const float elevation = glm::radians(30.0f), azimuth = glm::radians(45.0f);
    Vec3 best(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
              std::cos(elevation) * std::cos(azimuth));
    double best_dot = 0.05 * total;  // below this the surface is (nearly) closed
    for (Vec3 side : sides)
        if (glm::dot(sum, glm::dvec3(side)) > best_dot) {
            best_dot = glm::dot(sum, glm::dvec3(side));
            best = side;
        }
    return best;
}

// Most models (glTF samples, OBJ downloads) carry no light; rendered as they are they come out
// black with no hint why. They get a uniform white sky instead: the background for the
// physically based integrators, and the same radiance as global ambient light for the classic
// ones (a Lambertian surface under a uniform sky of radiance L, unoccluded, reflects albedo · L).
void light_the_unlit(Scene& scene, const std::string& path, Diagnostics& diagnostics) {
    const SceneCounts counts = scene.counts();
    if (counts.lights > 0 || counts.emissive_materials > 0 ||
        max_component(scene.ambient_light) > 0.0f || max_component(scene.background) > 0.0f ||
        scene.environment.has_map())
        return;
    scene.background = scene.ambient_light = Color(1.0f);
    diagnostics.warn(path +
                     ": no light, emissive surface, ambient or background: lit by a uniform "
                     "white sky (background and ambient 1; radiosity cannot use it and stays "
                     "black)");
}

void apply_lighting(Scene& scene, const LightingOverrides& lighting, Diagnostics& diagnostics) {
    if (lighting.background) scene.background = *lighting.background;
    if (lighting.environment_map)
        set_environment_map(scene, *lighting.environment_map, lighting.environment_intensity,
                            lighting.environment_rotation_degrees, diagnostics);
}

}  // namespace

Camera framing_camera(const Scene& scene) {
    Bounds3 b = scene.finite_bounds();
    if (b.empty()) return Camera::look_at(Vec3(0, 0, 5), Vec3(0.0f), Vec3(0, 1, 0), 45.0f);
    Vec3 center = b.center();
    float radius = std::max(0.5f * glm::length(b.extent()), 1e-3f);
    float fov = 45.0f;
    float distance = radius / std::sin(glm::radians(0.5f * fov));
    Camera camera =
        Camera::look_at(center + distance * viewing_direction(scene), center, Vec3(0, 1, 0), fov);
    camera.near_clip = std::max(1e-4f, 0.01f * radius);
    camera.far_clip = 2.0f * distance + 2.0f * radius;
    return camera;
}

Scene load_scene(const std::string& path, Diagnostics& diagnostics, RenderSection* render,
                 const LightingOverrides& lighting) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    Scene scene;
    if (ext == ".json") {
        load_json_scene(path, scene, diagnostics, render);
    } else if (ext == ".gltf" || ext == ".glb") {
        load_gltf(path, ImportOptions{}, scene, diagnostics);
    } else if (ext == ".obj") {
        load_obj(path, ImportOptions{}, scene, diagnostics);
    } else if (ext == ".pbrt") {
        load_pbrt(path, scene, diagnostics, render);
    } else if (ext == ".ply") {
        load_ply(path, ImportOptions{}, scene, diagnostics);
    } else {
        throw InputError(
            path, "",
            "unknown scene format '" + ext + "' (use .json, .gltf, .glb, .obj, .ply or .pbrt)");
    }
    if (!scene.has_camera) {
        scene.camera = framing_camera(scene);
        scene.has_camera = true;
    }
    apply_lighting(scene, lighting, diagnostics);
    light_the_unlit(scene, path, diagnostics);
    return scene;
}

Scene default_scene(Diagnostics& diagnostics, RenderSection* render,
                    const LightingOverrides& lighting) {
    Scene scene;
    load_json_scene_from_string(kDefaultSceneJson, "<built-in default scene>", ".", scene,
                                diagnostics, render);
    apply_lighting(scene, lighting, diagnostics);
    return scene;
}

}  // namespace glint
