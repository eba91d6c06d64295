#pragma once

#include "core/math.h"

namespace glint {

// Axis-aligned box; the default value is empty (min > max) so that growing it by a point works.
struct Bounds3 {
    Vec3 min{kInfinity};
    Vec3 max{-kInfinity};

    GLINT_HD bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    GLINT_HD void grow(Vec3 p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    GLINT_HD void grow(const Bounds3& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    GLINT_HD Vec3 extent() const { return max - min; }
    GLINT_HD Vec3 center() const { return 0.5f * (min + max); }
    GLINT_HD Vec3 corner(int i) const {
        return Vec3((i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z);
    }
};

}  // namespace glint
