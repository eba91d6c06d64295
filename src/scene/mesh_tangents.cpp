#include "scene/mesh_tangents.h"

#include <cmath>

namespace glint {

void compute_tangents(TriangleMesh& mesh, int uv_set) {
    const std::vector<Vec2>& uvs = uv_set == 1 ? mesh.uvs1 : mesh.uvs;
    if (uvs.size() != mesh.positions.size()) return;
    const size_t n = mesh.positions.size();
    std::vector<glm::dvec3> du(n, glm::dvec3(0.0)), dv(n, glm::dvec3(0.0)),
        face_normal(n, glm::dvec3(0.0));
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const uint32_t* idx = &mesh.indices[3 * t];
        const glm::dvec3 p0(mesh.positions[idx[0]]), e1 = glm::dvec3(mesh.positions[idx[1]]) - p0,
                                                     e2 = glm::dvec3(mesh.positions[idx[2]]) - p0;
        const glm::dvec2 w0(uvs[idx[0]]), d1 = glm::dvec2(uvs[idx[1]]) - w0,
                                          d2 = glm::dvec2(uvs[idx[2]]) - w0;
        const double det = d1.x * d2.y - d2.x * d1.y;
        const glm::dvec3 normal = glm::cross(e1, e2);
        // Each triangle weighs by its area (∂p/∂u scaled to that length, ∂p/∂v alike), so that
        // slivers and triangles squeezed in uv do not decide a vertex's frame.
        glm::dvec3 tu(0.0), tv(0.0);
        if (std::fabs(det) > 1e-20) {
            tu = (e1 * d2.y - e2 * d1.y) / det;
            tv = (e2 * d1.x - e1 * d2.x) / det;
            const double area = 0.5 * glm::length(normal);
            const double scale = glm::length(tu) > 0.0 ? area / glm::length(tu) : 0.0;
            tu *= scale;
            tv *= scale;
        }
        for (int k = 0; k < 3; ++k) {
            du[idx[k]] += tu;
            dv[idx[k]] += tv;
            face_normal[idx[k]] += normal;
        }
    }
    mesh.tangents.assign(n, Vec4(0.0f));
    for (size_t i = 0; i < n; ++i) {
        glm::dvec3 normal = mesh.normals.size() == n ? glm::dvec3(mesh.normals[i]) : face_normal[i];
        const double len = glm::length(normal);
        if (!(len > 0.0)) continue;
        normal /= len;
        glm::dvec3 t = du[i] - glm::dot(du[i], normal) * normal;
        const double tl = glm::length(t);
        if (!(tl > 0.0) || !std::isfinite(tl)) continue;
        t /= tl;
        const double up = glm::dot(glm::cross(normal, t), dv[i]);  // > 0: n × t runs along +v
        mesh.tangents[i] = Vec4(Vec3(t), up > 0.0 ? -1.0f : 1.0f);
    }
}

}  // namespace glint
