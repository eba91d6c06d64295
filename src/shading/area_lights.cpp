#include "shading/area_lights.h"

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
    scene.for_each_world_triangle([&](const Instance&, int32_t material, Vec3 a, Vec3 b, Vec3 c) {
        const Material& m = scene.materials[size_t(material)];
        if (max_component(m.emission) > 0.0f) add_triangle(m, a, b, c, out);
    });
    return out;
}

}  // namespace glint
