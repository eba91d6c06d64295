#include "shading/area_lights.h"

#include "scene/triangulate.h"

namespace glint {

namespace {

void add_triangle(const Material& m, Vec3 a, Vec3 b, Vec3 c, std::vector<EmissiveTriangle>& out) {
    Vec3 e1 = b - a, e2 = c - a;
    Vec3 cross = glm::cross(e1, e2);
    float twice_area = glm::length(cross);
    if (!(twice_area > 0.0f)) return;
    out.push_back(
        {a, e1, e2, cross / twice_area, 0.5f * twice_area, m.emission, m.two_sided_emission});
}

}  // namespace

std::vector<EmissiveTriangle> collect_emissive_triangles(const Scene& scene) {
    std::vector<EmissiveTriangle> out;
    for (const Instance& inst : scene.instances) {
        const Transform& t = inst.world_from_object;
        if (inst.kind == ShapeKind::kMesh) {
            const TriangleMesh& mesh = scene.meshes[inst.shape];
            for (size_t tri = 0; tri < mesh.triangle_count(); ++tri) {
                int32_t material = inst.material;
                if (!inst.override_face_materials && !mesh.face_materials.empty() &&
                    mesh.face_materials[tri] >= 0)
                    material = mesh.face_materials[tri];
                const Material& m = scene.materials[size_t(material)];
                if (max_component(m.emission) <= 0.0f) continue;
                const uint32_t* idx = &mesh.indices[3 * tri];
                add_triangle(m, t.point(mesh.positions[idx[0]]), t.point(mesh.positions[idx[1]]),
                             t.point(mesh.positions[idx[2]]), out);
            }
        } else if (inst.kind == ShapeKind::kPolygon) {
            const Material& m = scene.materials[size_t(inst.material)];
            if (max_component(m.emission) <= 0.0f) continue;
            const Polygon& p = scene.polygons[inst.shape];
            std::vector<Vec3> v(scene.polygon_vertices.begin() + p.first_vertex,
                                scene.polygon_vertices.begin() + p.first_vertex + p.vertex_count);
            std::vector<uint32_t> tris = triangulate_polygon(v, p.normal);
            for (size_t k = 0; k < tris.size(); k += 3)
                add_triangle(m, t.point(v[tris[k]]), t.point(v[tris[k + 1]]),
                             t.point(v[tris[k + 2]]), out);
        }
    }
    return out;
}

}  // namespace glint
