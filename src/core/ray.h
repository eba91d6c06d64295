#pragma once

#include "core/math.h"

namespace glint {

// A ray o + t·d for t in [t_min, t_max]. The direction need not be unit length: rays moved into
// object space keep the world-space parameter t, so hit distances compare across objects.
struct Ray {
    Vec3 origin;
    Vec3 direction;
    float t_min = 0.0f;
    float t_max = kInfinity;

    GLINT_HD Vec3 at(float t) const { return origin + t * direction; }
};

}  // namespace glint
