#include "scene/scene_fingerprint.h"

#include "core/fnv1a.h"

namespace glint {

namespace {

void add_material(Fnv1a& h, const Material& m) {
    for (const Color& c : {m.base_color, m.ambient, m.diffuse, m.specular, m.emission}) h.value(c);
    for (float f : {m.shininess, m.reflectivity, m.transmission, m.ior, m.metallic, m.roughness})
        h.value(f);
    h.value(m.base_color_map.texture);
    h.value(m.base_color_map.uv_transform);
    h.value(m.metallic_roughness_map.texture);
    h.value(m.metallic_roughness_map.uv_transform);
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
    h.value(scene.background);
    h.value(scene.environment.map);
    h.value(scene.environment.intensity);
    h.value(scene.environment.rotation_degrees);
    return h.hash();
}

}  // namespace glint
