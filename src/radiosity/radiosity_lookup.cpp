#include "radiosity/radiosity_lookup.h"

#include <algorithm>

namespace glint {

Color radiosity_at(const PatchMesh& mesh, const RadiositySolution& solution, const Hit& hit) {
    int32_t index = hit.front_face ? mesh.front[hit.primitive] : mesh.back[hit.primitive];
    if (index < 0) return Color(0.0f);  // the back of a one-sided surface
    const Patch& p = mesh.patches[size_t(index)];
    // Barycentric coordinates of the hit by sub-triangle areas (the hit lies in the plane).
    Vec3 n = glm::cross(p.corners[1] - p.corners[0], p.corners[2] - p.corners[0]);
    float inv = 1.0f / glm::dot(n, n);
    float b1 = glm::dot(glm::cross(hit.position - p.corners[0], p.corners[2] - p.corners[0]), n),
          b2 = glm::dot(glm::cross(p.corners[1] - p.corners[0], hit.position - p.corners[0]), n);
    b1 = std::clamp(b1 * inv, 0.0f, 1.0f);
    b2 = std::clamp(b2 * inv, 0.0f, 1.0f - b1);
    const auto& c = solution.corner_radiance[size_t(index)];
    return (1.0f - b1 - b2) * c[0] + b1 * c[1] + b2 * c[2];
}

}  // namespace glint
