#include "accel/accelerator.h"

#include "accel/brute_force.h"
#include "accel/bvh_accelerator.h"
#include "accel/embree_accelerator.h"
#include "core/error.h"

namespace glint {

std::unique_ptr<Accelerator> make_accelerator(const Scene& scene, AcceleratorKind kind) {
    switch (kind) {
        case AcceleratorKind::kBvh:
            return std::make_unique<BvhAccelerator>(scene);
        case AcceleratorKind::kEmbree:
            return std::make_unique<EmbreeAccelerator>(scene);
        case AcceleratorKind::kBruteForce:
            return std::make_unique<BruteForceIntersector>(scene);
    }
    return nullptr;
}

}  // namespace glint
