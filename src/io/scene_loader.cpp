#include "io/scene_loader.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "io/default_scene.h"
#include "io/gltf_loader.h"
#include "io/json_scene_loader.h"
#include "io/obj_loader.h"

namespace glint {

Camera framing_camera(const Scene& scene) {
    Bounds3 b = scene.finite_bounds();
    if (b.empty()) return Camera::look_at(Vec3(0, 0, 5), Vec3(0.0f), Vec3(0, 1, 0), 45.0f);
    Vec3 center = b.center();
    float radius = std::max(0.5f * glm::length(b.extent()), 1e-3f);
    float fov = 45.0f;
    float distance = radius / std::sin(glm::radians(0.5f * fov));
    Camera camera =
        Camera::look_at(center + Vec3(0.0f, 0.0f, distance), center, Vec3(0, 1, 0), fov);
    camera.near_clip = std::max(1e-4f, 0.01f * radius);
    camera.far_clip = 2.0f * distance + 2.0f * radius;
    return camera;
}

Scene load_scene(const std::string& path, Diagnostics& diagnostics) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    Scene scene;
    if (ext == ".json") {
        load_json_scene(path, scene, diagnostics);
    } else if (ext == ".gltf" || ext == ".glb") {
        load_gltf(path, ImportOptions{}, scene, diagnostics);
    } else if (ext == ".obj") {
        load_obj(path, ImportOptions{}, scene, diagnostics);
    } else {
        throw InputError(path, "",
                         "unknown scene format '" + ext + "' (use .json, .gltf, .glb or .obj)");
    }
    if (!scene.has_camera) {
        scene.camera = framing_camera(scene);
        scene.has_camera = true;
    }
    return scene;
}

Scene default_scene(Diagnostics& diagnostics) {
    Scene scene;
    load_json_scene_from_string(kDefaultSceneJson, "<built-in default scene>", ".", scene,
                                diagnostics);
    return scene;
}

}  // namespace glint
