#include "shading/sphere_lights.h"

#include <cmath>

namespace glint {

std::vector<EmissiveSphere> collect_emissive_spheres(const Scene& scene) {
    std::vector<EmissiveSphere> out;
    for (uint32_t i = 0; i < scene.instances.size(); ++i) {
        const Instance& inst = scene.instances[i];
        if (inst.kind != ShapeKind::kSphere) continue;
        const Material& m = scene.materials[size_t(inst.material)];
        if (!(max_component(m.emission) > 0.0f)) continue;
        const Sphere& s = scene.spheres[inst.shape];
        const Mat4& world = inst.world_from_object.matrix;
        const float det = std::fabs(glm::determinant(Mat3(world)));
        if (!(det > 0.0f)) continue;
        EmissiveSphere e;
        e.instance = i;
        e.world_from_object = world;
        e.normal_from_object = glm::transpose(glm::inverse(Mat3(world)));
        e.object_from_world = glm::inverse(world);
        e.det = det;
        e.center = s.center;
        e.radius = s.radius;
        e.radiance = m.emission;
        e.two_sided = m.two_sided_emission;
        e.area = 4.0f * kPi * s.radius * s.radius * std::pow(det, 2.0f / 3.0f);
        out.push_back(e);
    }
    return out;
}

}  // namespace glint
