#include <cmath>

#include "api/api_errors.h"
#include "api/scene_impl.h"
#include "io/scene_loader.h"

namespace glint::api {

namespace {

Vec3 from_internal(glint::Vec3 v) { return {v.x, v.y, v.z}; }
glint::Vec3 to_internal(const Vec3& v) { return {v[0], v[1], v[2]}; }

void check_finite(const Vec3& v, const char* what) {
    for (float x : v)
        if (!std::isfinite(x)) throw Error(std::string(what) + ": must be finite");
}

}  // namespace

Scene::Scene() : impl_(std::make_unique<Impl>()) {}
Scene::~Scene() = default;
Scene::Scene(const Scene& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Scene& Scene::operator=(const Scene& other) {
    if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
    return *this;
}
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

Scene Scene::load(const std::string& path) {
    Scene s;
    with_errors([&] {
        Diagnostics diagnostics;
        s.impl_->scene = load_scene(path, diagnostics, &s.impl_->render);
        s.impl_->warnings = diagnostics.warnings;
    });
    return s;
}

Scene Scene::built_in() {
    Scene s;
    with_errors([&] {
        Diagnostics diagnostics;
        s.impl_->scene = default_scene(diagnostics, &s.impl_->render);
        s.impl_->warnings = diagnostics.warnings;
    });
    return s;
}

const std::vector<std::string>& Scene::warnings() const { return impl_->warnings; }

Camera Scene::camera() const {
    const glint::Camera& c = impl_->scene.camera;
    Camera out;
    const glint::Vec3 eye = c.eye(), forward = -glm::normalize(glint::Vec3(c.world_from_view[2]));
    out.eye = from_internal(eye);
    out.target = from_internal(eye + forward);
    out.up = from_internal(glm::normalize(glint::Vec3(c.world_from_view[1])));
    out.projection = Projection(c.projection);
    out.fov_degrees = c.vertical_fov_degrees;
    out.ortho_height = c.ortho_height;
    out.aperture_radius = c.aperture_radius;
    out.focus_distance = c.focus_distance;
    out.near_clip = c.near_clip;
    out.far_clip = c.far_clip;
    return out;
}

void Scene::set_camera(const Camera& camera) {
    check_finite(camera.eye, "camera eye");
    check_finite(camera.target, "camera target");
    check_finite(camera.up, "camera up");
    const glint::Vec3 eye = to_internal(camera.eye), target = to_internal(camera.target),
                      up = to_internal(camera.up);
    if (glm::length(target - eye) == 0.0f) throw Error("camera: eye and target are the same point");
    if (glm::length(glm::cross(target - eye, up)) == 0.0f)
        throw Error("camera: up is parallel to the viewing direction");
    if (!(camera.fov_degrees > 0.0f && camera.fov_degrees < 180.0f))
        throw Error("camera: fov_degrees must be between 0 and 180");
    if (!(camera.ortho_height > 0.0f && camera.focus_distance > 0.0f &&
          camera.aperture_radius >= 0.0f && std::isfinite(camera.aperture_radius)))
        throw Error(
            "camera: ortho_height and focus_distance must be positive, the aperture "
            "radius finite and not negative");
    if (!(camera.near_clip > 0.0f && camera.far_clip > camera.near_clip))
        throw Error("camera: needs 0 < near_clip < far_clip");
    if (camera.aperture_radius > 0.0f && camera.projection != Projection::kPerspective)
        throw Error("camera: a thin lens needs the perspective projection");
    glint::Camera c = glint::Camera::look_at(eye, target, up, camera.fov_degrees);
    c.projection = glint::Projection(camera.projection);
    c.ortho_height = camera.ortho_height;
    c.aperture_radius = camera.aperture_radius;
    c.focus_distance = camera.focus_distance;
    c.near_clip = camera.near_clip;
    c.far_clip = camera.far_clip;
    impl_->scene.camera = c;
    impl_->scene.has_camera = true;
}

size_t Scene::material_count() const { return impl_->scene.materials.size(); }

Material Scene::material(size_t index) const {
    if (index >= material_count())
        throw Error("material " + std::to_string(index) + ": no such material");
    const glint::Material& m = impl_->scene.materials[index];
    return {m.name,
            from_internal(m.base_color),
            from_internal(m.emission),
            m.metallic,
            m.roughness,
            m.transmission,
            m.ior,
            m.metallic_roughness};
}

void Scene::set_material(size_t index, const Material& material) {
    if (index >= material_count())
        throw Error("material " + std::to_string(index) + ": no such material");
    for (const Vec3& c : {material.base_color, material.emission})
        for (float x : c)
            if (!(x >= 0.0f && std::isfinite(x)))
                throw Error("material '" + material.name +
                            "': colours must be finite, not negative");
    for (float x : {material.metallic, material.roughness, material.transmission})
        if (!(x >= 0.0f && x <= 1.0f))
            throw Error("material '" + material.name +
                        "': metallic, roughness and transmission must be in [0, 1]");
    if (!(material.ior >= 1.0f && material.ior <= 10.0f))
        throw Error("material '" + material.name + "': ior must be in [1, 10]");
    glint::Material& m = impl_->scene.materials[index];
    m.name = material.name;
    m.set_base_color(to_internal(material.base_color));
    m.emission = to_internal(material.emission);
    m.metallic = material.metallic;
    m.roughness = material.roughness;
    m.transmission = material.transmission;
    m.ior = material.ior;
    m.metallic_roughness = material.metallic_roughness;
}

size_t Scene::add_material(const Material& material) {
    impl_->scene.materials.emplace_back();
    try {
        set_material(material_count() - 1, material);
    } catch (...) {
        impl_->scene.materials.pop_back();
        throw;
    }
    return material_count() - 1;
}

size_t Scene::add_mesh(std::span<const float> positions, std::span<const uint32_t> indices,
                       size_t material, std::span<const float> normals,
                       std::span<const float> uvs) {
    const size_t vertices = positions.size() / 3;
    if (positions.size() % 3 != 0 || vertices == 0)
        throw Error("add_mesh: positions must be x, y, z per vertex (at least one)");
    if (indices.size() % 3 != 0 || indices.empty())
        throw Error("add_mesh: indices must be three per triangle (at least one)");
    if (!normals.empty() && normals.size() != positions.size())
        throw Error("add_mesh: normals must be x, y, z per vertex, as many as positions");
    if (!uvs.empty() && uvs.size() != 2 * vertices)
        throw Error("add_mesh: uvs must be u, v per vertex");
    if (material >= material_count())
        throw Error("add_mesh: material " + std::to_string(material) + " does not exist");
    for (float x : positions)
        if (!std::isfinite(x)) throw Error("add_mesh: positions must be finite");
    glint::TriangleMesh mesh;
    for (size_t i = 0; i < vertices; ++i)
        mesh.positions.emplace_back(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    for (size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] >= vertices)
            throw Error("add_mesh: index " + std::to_string(i) + " is " +
                        std::to_string(indices[i]) + ", beyond the " + std::to_string(vertices) +
                        " vertices");
        mesh.indices.push_back(indices[i]);
    }
    for (size_t i = 0; i < normals.size() / 3; ++i) {
        const glint::Vec3 n(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
        const float length = glm::length(n);
        if (!(length > 0.0f && std::isfinite(length)))
            throw Error("add_mesh: normal " + std::to_string(i) + " is zero or not finite");
        mesh.normals.push_back(n / length);
    }
    for (size_t i = 0; i < uvs.size() / 2; ++i) mesh.uvs.emplace_back(uvs[2 * i], uvs[2 * i + 1]);
    glint::Scene& scene = impl_->scene;
    glint::Instance instance;
    instance.name = "mesh " + std::to_string(scene.meshes.size());
    instance.kind = glint::ShapeKind::kMesh;
    instance.shape = uint32_t(scene.meshes.size());
    instance.material = int32_t(material);
    scene.meshes.push_back(std::move(mesh));
    scene.instances.push_back(instance);
    return scene.instances.size() - 1;
}

void Scene::add_point_light(Vec3 position, Vec3 color, float intensity) {
    check_finite(position, "add_point_light: position");
    for (float x : color)
        if (!(x >= 0.0f && std::isfinite(x)))
            throw Error("add_point_light: colour must be finite, not negative");
    if (!(intensity >= 0.0f && std::isfinite(intensity)))
        throw Error("add_point_light: intensity must be finite, not negative");
    glint::Light light;
    light.type = glint::LightType::kPoint;
    light.position = to_internal(position);
    light.color = to_internal(color);
    light.intensity = intensity;
    impl_->scene.lights.push_back(light);
}

void Scene::set_background(Vec3 radiance) {
    for (float x : radiance)
        if (!(x >= 0.0f && std::isfinite(x)))
            throw Error("set_background: radiance must be finite, not negative");
    impl_->scene.background = to_internal(radiance);
}

size_t Scene::object_count() const { return impl_->scene.instances.size(); }

}  // namespace glint::api
