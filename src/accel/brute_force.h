#pragma once

#include "accel/hit.h"
#include "core/ray.h"
#include "scene/scene.h"

namespace glint {

// Tests every primitive of every instance: O(n) per ray, no build step. The reference that
// faster accelerators are checked against.
class BruteForceIntersector {
  public:
    explicit BruteForceIntersector(const Scene& scene) : scene_(scene) {}

    bool intersect(const Ray& ray, Hit& hit) const;

  private:
    const Scene& scene_;
};

}  // namespace glint
