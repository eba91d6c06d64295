#pragma once

#include "accel/accelerator.h"

namespace glint {

// Tests every primitive of every instance: O(n) per ray, no build step. The reference that
// faster accelerators are checked against.
class BruteForceIntersector : public Accelerator {
  public:
    explicit BruteForceIntersector(const Scene& scene) : scene_(scene) {}

    bool intersect(const Ray& ray, Hit& hit) const override;
    bool occluded(const Ray& ray) const override;

  private:
    const Scene& scene_;
};

}  // namespace glint
