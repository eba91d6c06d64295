#pragma once

#include <cmath>

#include "core/math.h"

namespace glint {

// The two ways glint builds axes around a unit normal. They differ on purpose: `Frame` is
// continuous almost everywhere (shading frames, where a jump would show as a seam in sampled
// directions), `tangent_frame` keeps world y as "up" where it can (planar uv coordinates, which a
// user expects to line up with the world axes).

// An orthonormal basis with `n` as z, to move directions into a shading frame and back.
struct Frame {
    Vec3 x, y, z;

    GLINT_HD static Frame from_z(Vec3 n) {
        // Duff et al. 2017, "Building an orthonormal basis, revisited": branch-free, continuous
        // except where n.z changes sign.
        float sign = std::copysign(1.0f, n.z);
        float a = -1.0f / (sign + n.z), b = n.x * n.y * a;
        return {Vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x),
                Vec3(b, sign + n.y * n.y * a, -n.y), n};
    }
    GLINT_HD Vec3 to_local(Vec3 v) const {
        return Vec3(glm::dot(v, x), glm::dot(v, y), glm::dot(v, z));
    }
    GLINT_HD Vec3 to_world(Vec3 v) const { return v.x * x + v.y * y + v.z * z; }
};

// Two axes spanning the plane perpendicular to unit n, for planar uv coordinates.
GLINT_HD inline void tangent_frame(Vec3 n, Vec3& tangent, Vec3& bitangent) {
    Vec3 helper = std::fabs(n.y) < 0.999f ? Vec3(0.0f, 1.0f, 0.0f) : Vec3(1.0f, 0.0f, 0.0f);
    tangent = glm::normalize(glm::cross(helper, n));
    bitangent = glm::cross(n, tangent);
}

}  // namespace glint
