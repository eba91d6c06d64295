#include "shading/area_lights.h"

#include "scene/tessellation.h"

namespace glint {

namespace {

void add_triangle(const Scene& scene, const Instance& inst, uint32_t triangle, const Material& m,
                  Vec3 a, Vec3 b, Vec3 c, std::vector<EmissiveTriangle>& out) {
    Vec3 e1 = b - a, e2 = c - a;
    Vec3 cross = glm::cross(e1, e2);
    float twice_area = glm::length(cross);
    if (!(twice_area > 0.0f)) return;
    EmissiveTriangle& t = out.emplace_back(EmissiveTriangle{
        a, e1, e2, cross / twice_area, 0.5f * twice_area, m.emission, m.two_sided_emission});
    if (!m.emission_map.present() || inst.kind != ShapeKind::kMesh) return;
    const TriangleMesh& mesh = scene.meshes[inst.shape];
    const std::vector<Vec2>& uvs = m.emission_map.uv_set == 1 ? mesh.uvs1 : mesh.uvs;
    if (uvs.empty()) return;
    t.texture = m.emission_map.texture;
    t.uv_transform = m.emission_map.uv_transform;
    for (int k = 0; k < 3; ++k) t.uv[k] = uvs[mesh.indices[3 * size_t(triangle) + size_t(k)]];
}

}  // namespace

std::vector<EmissiveTriangle> collect_emissive_triangles(const Scene& scene) {
    std::vector<EmissiveTriangle> out;
    scene.for_each_world_triangle(
        [&](const Instance& inst, int32_t material, uint32_t triangle, Vec3 a, Vec3 b, Vec3 c) {
            const Material& m = scene.materials[size_t(material)];
            if (max_component(m.emission) > 0.0f)
                add_triangle(scene, inst, triangle, m, a, b, c, out);
        });
    // A box's six faces, as two triangles each facing out, are its emitting surface.
    for (const Instance& inst : scene.instances) {
        if (inst.kind != ShapeKind::kBox) continue;
        const Material& m = scene.materials[size_t(inst.material)];
        if (!(max_component(m.emission) > 0.0f)) continue;
        for (TriangleBatch& batch : tessellate_instance(scene, inst, Vec3(0.0f), 0.0f)) {
            place_in_world(batch, inst.world_from_object);
            for (size_t k = 0; k + 2 < batch.indices.size(); k += 3)
                add_triangle(scene, inst, uint32_t(k / 3), m,
                             batch.vertices[batch.indices[k]].position,
                             batch.vertices[batch.indices[k + 1]].position,
                             batch.vertices[batch.indices[k + 2]].position, out);
        }
    }
    return out;
}

}  // namespace glint
