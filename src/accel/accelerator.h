#pragma once

#include <memory>
#include <string>

#include "accel/hit.h"
#include "core/named_values.h"
#include "core/ray.h"
#include "scene/scene.h"

namespace glint {

// Closest-hit and any-hit queries over a whole scene. The implementations (our BVH, Embree, brute
// force) agree hit for hit; integrators see only this interface. A virtual call per ray is noise
// beside a traversal; the GPU backend will call the BVH directly.
class Accelerator {
  public:
    virtual ~Accelerator() = default;
    virtual bool intersect(const Ray& ray, Hit& hit) const = 0;
    // True when anything blocks the ray within (t_min, t_max): shadow rays.
    virtual bool occluded(const Ray& ray) const = 0;
};

enum class AcceleratorKind { kBvh, kEmbree, kBruteForce };

inline constexpr NamedValue<AcceleratorKind> kAcceleratorNames[] = {
    {"bvh", AcceleratorKind::kBvh},
    {"embree", AcceleratorKind::kEmbree},
    {"brute-force", AcceleratorKind::kBruteForce}};
std::unique_ptr<Accelerator> make_accelerator(const Scene& scene, AcceleratorKind kind);

}  // namespace glint
