#include "scene/scene.h"

#include "scene/triangulate.h"

namespace glint {

Scene::Scene() {
    Material fallback;
    fallback.name = "default";
    materials.push_back(fallback);
}

int32_t Scene::add_material(Material m) {
    materials.push_back(std::move(m));
    return int32_t(materials.size() - 1);
}

uint32_t Scene::add_polygon(const std::vector<Vec3>& vertices) {
    Polygon p;
    p.first_vertex = uint32_t(polygon_vertices.size());
    p.vertex_count = uint32_t(vertices.size());
    p.normal = polygon_normal(vertices);
    polygon_vertices.insert(polygon_vertices.end(), vertices.begin(), vertices.end());
    polygons.push_back(p);
    return uint32_t(polygons.size() - 1);
}

int32_t Scene::material_of(const Instance& inst, uint32_t primitive) const {
    if (inst.kind == ShapeKind::kMesh && !inst.override_face_materials) {
        const std::vector<int32_t>& faces = meshes[inst.shape].face_materials;
        if (!faces.empty() && faces[primitive] >= 0) return faces[primitive];
    }
    return inst.material;
}

SceneCounts Scene::counts() const {
    SceneCounts c;
    c.objects = instances.size();
    for (const Instance& inst : instances) {
        switch (inst.kind) {
            case ShapeKind::kMesh:
                c.triangles += meshes[inst.shape].triangle_count();
                break;
            case ShapeKind::kSphere:
                ++c.spheres;
                break;
            case ShapeKind::kPlane:
                ++c.planes;
                break;
            case ShapeKind::kPolygon:
                ++c.polygons;
                break;
            case ShapeKind::kBox:
                ++c.boxes;
                break;
        }
    }
    c.lights = lights.size();
    for (const Material& m : materials) c.emissive_materials += max_component(m.emission) > 0.0f;
    c.materials = materials.size() - 1;  // the built-in default does not count
    c.textures = textures.size();
    return c;
}

Bounds3 Scene::object_bounds(const Instance& inst) const {
    Bounds3 b;
    switch (inst.kind) {
        case ShapeKind::kMesh:
            b = meshes[inst.shape].bounds();
            break;
        case ShapeKind::kSphere: {
            const Sphere& s = spheres[inst.shape];
            b.grow(s.center - Vec3(s.radius));
            b.grow(s.center + Vec3(s.radius));
            break;
        }
        case ShapeKind::kPlane:
            break;
        case ShapeKind::kPolygon: {
            const Polygon& p = polygons[inst.shape];
            for (uint32_t i = 0; i < p.vertex_count; ++i)
                b.grow(polygon_vertices[p.first_vertex + i]);
            break;
        }
        case ShapeKind::kBox: {
            b.grow(boxes[inst.shape].min);
            b.grow(boxes[inst.shape].max);
            break;
        }
    }
    return b;
}

Bounds3 Scene::finite_bounds() const {
    Bounds3 b;
    for (const Instance& inst : instances)
        b.grow(inst.world_from_object.apply(object_bounds(inst)));
    return b;
}

}  // namespace glint
