#include "scene/tessellation.h"

#include <functional>
#include <map>

#include "core/frame.h"
#include "scene/triangulate.h"

namespace glint {

namespace {

void add_grid(TriangleBatch& out, int nu, int nv,
              const std::function<SurfaceVertex(float, float)>& at) {
    uint32_t base = uint32_t(out.vertices.size());
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i)
            out.vertices.push_back(at(float(i) / float(nu), float(j) / float(nv)));
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            uint32_t a = base + uint32_t(j * (nu + 1) + i), b = a + 1, c = a + uint32_t(nu + 1),
                     d = c + 1;
            out.indices.insert(out.indices.end(), {a, b, d, a, d, c});
        }
}

std::vector<TriangleBatch> mesh_batches(const Scene& scene, const Instance& inst) {
    const TriangleMesh& mesh = scene.meshes[inst.shape];
    std::map<int32_t, TriangleBatch> batches;
    if (mesh.face_materials.empty() || inst.override_face_materials) {  // one batch: size it once
        batches[inst.material].vertices.reserve(3 * mesh.triangle_count());
        batches[inst.material].indices.reserve(3 * mesh.triangle_count());
    }
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        int32_t material = scene.material_of(inst, uint32_t(t));
        TriangleBatch& batch = batches[material];
        batch.material = material;
        const uint32_t* idx = &mesh.indices[3 * t];
        Vec3 face = glm::cross(mesh.positions[idx[1]] - mesh.positions[idx[0]],
                               mesh.positions[idx[2]] - mesh.positions[idx[0]]);
        float len = glm::length(face);
        face = len > 0.0f ? face / len : Vec3(0, 0, 1);
        // Corners are copied per triangle: simple, and right for faceted meshes.
        for (int k = 0; k < 3; ++k) {
            uint32_t i = idx[k];
            Vec3 n = mesh.normals.empty() ? face : mesh.normals[i];
            float nl = glm::length(n);
            batch.indices.push_back(uint32_t(batch.vertices.size()));
            SurfaceVertex& v = batch.vertices.emplace_back(
                SurfaceVertex{mesh.positions[i], nl > 0.0f ? n / nl : face,
                              mesh.uvs.empty() ? Vec2(0.0f) : mesh.uvs[i]});
            if (!mesh.uvs1.empty()) v.uv1 = mesh.uvs1[i];
            if (!mesh.colors.empty()) {
                v.color = Color(mesh.colors[i]);
                v.alpha = mesh.colors[i].w;
            }
            if (!mesh.tangents.empty()) v.tangent = mesh.tangents[i];
        }
    }
    std::vector<TriangleBatch> out;
    for (auto& [material, batch] : batches) out.push_back(std::move(batch));
    return out;
}

SurfaceVertex midpoint(const SurfaceVertex& a, const SurfaceVertex& b) {
    return blend_vertices(0.5f * (a.position + b.position), a, b, b, Vec3(0.5f, 0.5f, 0.0f));
}

}  // namespace

void subdivide(TriangleBatch& batch, int levels) {
    for (int level = 0; level < levels; ++level) {
        TriangleBatch finer;
        finer.material = batch.material;
        for (size_t t = 0; t + 2 < batch.indices.size(); t += 3) {
            const SurfaceVertex& a = batch.vertices[batch.indices[t]];
            const SurfaceVertex& b = batch.vertices[batch.indices[t + 1]];
            const SurfaceVertex& c = batch.vertices[batch.indices[t + 2]];
            SurfaceVertex ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            const SurfaceVertex* children[4][3] = {
                {&a, &ab, &ca}, {&ab, &b, &bc}, {&ca, &bc, &c}, {&ab, &bc, &ca}};
            for (const auto& child : children)
                for (const SurfaceVertex* v : child) {
                    finer.indices.push_back(uint32_t(finer.vertices.size()));
                    finer.vertices.push_back(*v);
                }
        }
        batch = std::move(finer);
    }
}

SurfaceVertex blend_vertices(Vec3 position, const SurfaceVertex& a, const SurfaceVertex& b,
                             const SurfaceVertex& c, Vec3 w) {
    auto mix = [&](auto x, auto y, auto z) { return w.x * x + w.y * y + w.z * z; };
    SurfaceVertex v;
    v.position = position;
    Vec3 n = mix(a.normal, b.normal, c.normal);
    float len = glm::length(n);
    v.normal = len > 0.0f ? n / len : a.normal;
    v.uv = mix(a.uv, b.uv, c.uv);
    v.color = mix(a.color, b.color, c.color);
    v.alpha = mix(a.alpha, b.alpha, c.alpha);
    v.uv1 = mix(a.uv1, b.uv1, c.uv1);
    v.tangent = Vec4(Vec3(mix(a.tangent, b.tangent, c.tangent)), a.tangent.w);
    return v;
}

void place_in_world(TriangleBatch& batch, const Transform& world_from_object) {
    const glm::dmat4 m(world_from_object.matrix);
    const Mat3 normal_matrix(glm::transpose(world_from_object.inverse));
    for (SurfaceVertex& v : batch.vertices) {
        v.position = Vec3(m * glm::dvec4(glm::dvec3(v.position), 1.0));
        Vec3 n = normal_matrix * v.normal;
        float len = glm::length(n);
        if (len > 0.0f) v.normal = n / len;
        if (v.tangent != Vec4(0.0f)) {
            // A mirror flips the frame's handedness along with the winding.
            Vec3 t = world_from_object.vector(Vec3(v.tangent));
            float tl = glm::length(t);
            float w = world_from_object.flips_handedness() ? -v.tangent.w : v.tangent.w;
            v.tangent = tl > 0.0f ? Vec4(t / tl, w) : Vec4(0.0f);
        }
    }
    if (world_from_object.flips_handedness())
        for (size_t i = 0; i + 2 < batch.indices.size(); i += 3)
            std::swap(batch.indices[i + 1], batch.indices[i + 2]);
}

std::vector<TriangleBatch> tessellate_instance(const Scene& scene, const Instance& inst,
                                               Vec3 eye_world, float extent, int sphere_columns) {
    if (inst.kind == ShapeKind::kMesh) return mesh_batches(scene, inst);
    TriangleBatch batch;
    batch.material = inst.material;
    switch (inst.kind) {
        case ShapeKind::kSphere: {
            const Sphere s = scene.spheres[inst.shape];
            add_grid(batch, sphere_columns, sphere_columns / 2, [&](float u, float v) {
                // The ray tracer's parameterisation: u around from +x towards −z, v from the south
                // pole.
                float phi = 2.0f * kPi * u, theta = kPi * v;
                // The seam column (u = 1) and the poles exactly where u = 0 and the poles are:
                // float sines of 2π and π are not 0, and would leave the grid open there.
                float sin_t = v == 0.0f || v == 1.0f ? 0.0f : std::sin(theta);
                float cos_t = v == 0.0f ? 1.0f : v == 1.0f ? -1.0f : std::cos(theta);
                float sin_p = u == 1.0f ? 0.0f : std::sin(phi);
                float cos_p = u == 1.0f ? 1.0f : std::cos(phi);
                Vec3 n(sin_t * cos_p, -cos_t, -sin_t * sin_p);
                return SurfaceVertex{s.center + s.radius * n, n, Vec2(u, v)};
            });
            // ∂p/∂u × ∂p/∂v points outwards: the grid is counter-clockwise seen from outside.
            break;
        }
        case ShapeKind::kPlane: {
            const Plane& p = scene.planes[inst.shape];
            Vec3 eye = inst.world_from_object.inverse_point(eye_world);
            Vec3 center = eye - glm::dot(eye - p.point, p.normal) * p.normal;
            Vec3 t, b;
            tangent_frame(p.normal, t, b);
            add_grid(batch, 64, 64, [&](float u, float v) {
                Vec3 q = center + (2.0f * u - 1.0f) * extent * t + (2.0f * v - 1.0f) * extent * b;
                Vec3 local = q - p.point;
                return SurfaceVertex{q, p.normal, Vec2(glm::dot(local, t), glm::dot(local, b))};
            });
            // t × b = n: the grid (u along t, v along b) winds counter-clockwise about the normal.
            break;
        }
        case ShapeKind::kPolygon: {
            const Polygon& poly = scene.polygons[inst.shape];
            std::vector<Vec3> v(
                scene.polygon_vertices.begin() + poly.first_vertex,
                scene.polygon_vertices.begin() + poly.first_vertex + poly.vertex_count);
            Vec3 t, b;
            tangent_frame(poly.normal, t, b);
            for (Vec3 q : v)
                batch.vertices.push_back(
                    {q, poly.normal, Vec2(glm::dot(q - v[0], t), glm::dot(q - v[0], b))});
            batch.indices = triangulate_polygon(v, poly.normal);
            break;
        }
        case ShapeKind::kBox: {
            const Box& box = scene.boxes[inst.shape];
            for (int axis = 0; axis < 3; ++axis)
                for (int side = 0; side < 2; ++side) {
                    Vec3 n(0.0f);
                    n[axis] = side ? 1.0f : -1.0f;
                    int ua = (axis + 1) % 3, va = (axis + 2) % 3;
                    add_grid(batch, 1, 1, [&](float u, float v) {
                        Vec3 q;
                        q[axis] = side ? box.max[axis] : box.min[axis];
                        // Exact at both ends: a corner is the box's min or max bit for bit,
                        // so boxes that abut share their corners.
                        q[ua] = (1.0f - u) * box.min[ua] + u * box.max[ua];
                        q[va] = (1.0f - v) * box.min[va] + v * box.max[va];
                        return SurfaceVertex{q, n, Vec2(u, v)};
                    });
                    // e_ua × e_va = e_axis: counter-clockwise about +axis; flip the −axis face.
                    if (!side) {
                        size_t first = batch.indices.size() - 6;
                        for (size_t i = first; i < batch.indices.size(); i += 3)
                            std::swap(batch.indices[i + 1], batch.indices[i + 2]);
                    }
                }
            break;
        }
        case ShapeKind::kMesh:
            break;
    }
    return {batch};
}

}  // namespace glint
