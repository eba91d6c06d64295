#include "scene/scene_fingerprint.h"

#include <string>
#include <type_traits>
#include <vector>

namespace glint {

namespace {

class Fnv1a {
  public:
    void bytes(const void* data, size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 0x100000001B3ull;
    }
    template <typename T>
    void value(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes(&v, sizeof v);
    }
    template <typename T>
    void values(const std::vector<T>& v) {
        value(v.size());
        if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
    }
    void text(const std::string& s) {
        value(s.size());
        bytes(s.data(), s.size());
    }
    uint64_t hash() const { return hash_; }

  private:
    uint64_t hash_ = 0xCBF29CE484222325ull;
};

void add_material(Fnv1a& h, const Material& m) {
    for (const Color& c : {m.base_color, m.ambient, m.diffuse, m.specular, m.emission}) h.value(c);
    for (float f : {m.shininess, m.reflectivity, m.transmission, m.ior, m.metallic, m.roughness})
        h.value(f);
    h.value(m.base_color_texture);
    h.value(m.base_color_uv_transform);
    for (bool b : {m.two_sided_emission, m.one_sided, m.unlit, m.metallic_roughness}) h.value(b);
}

}  // namespace

uint64_t scene_fingerprint(const Scene& scene) {
    Fnv1a h;
    for (const TriangleMesh& mesh : scene.meshes) {
        h.values(mesh.positions);
        h.values(mesh.normals);
        h.values(mesh.uvs);
        h.values(mesh.indices);
        h.values(mesh.face_materials);
    }
    h.values(scene.spheres);
    h.values(scene.planes);
    h.values(scene.polygons);
    h.values(scene.polygon_vertices);
    h.values(scene.boxes);
    for (const Instance& inst : scene.instances) {
        h.value(inst.kind);
        h.value(inst.shape);
        h.value(inst.world_from_object.matrix);
        h.value(inst.material);
        h.value(inst.override_face_materials);
    }
    for (const Material& m : scene.materials) add_material(h, m);
    for (const Texture& t : scene.textures) {
        h.value(t.width);
        h.value(t.height);
        h.values(t.texels);
    }
    h.values(scene.lights);
    h.value(scene.camera.world_from_view);
    h.value(scene.camera.vertical_fov_degrees);
    h.value(scene.camera.aspect);
    const RenderSettings& s = scene.settings;
    h.value(s.width);
    h.value(s.height);
    h.text(s.integrator);
    h.value(s.max_depth);
    h.value(s.seed);
    h.value(s.background);
    h.value(s.next_event);
    h.text(s.filter);
    h.text(s.sampler);
    return h.hash();
}

}  // namespace glint
