#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "accel/accelerator.h"

namespace glint {

// Embree 3 behind glint's interface: the oracle of the tests and the speed anchor of the
// benchmark. Meshes are Embree triangle geometries in scenes of their own, placed by instances;
// analytic shapes are user geometries calling glint's own intersection routines; back faces of
// one-sided materials are rejected by a filter, as glint's BVH rejects them.
class EmbreeAccelerator : public Accelerator {
  public:
    explicit EmbreeAccelerator(const Scene& scene);
    ~EmbreeAccelerator() override;
    EmbreeAccelerator(const EmbreeAccelerator&) = delete;
    EmbreeAccelerator& operator=(const EmbreeAccelerator&) = delete;

    bool intersect(const Ray& ray, Hit& hit) const override;
    bool occluded(const Ray& ray) const override;

    // Callbacks' view of one analytic instance (Embree keeps a pointer to it).
    struct InstanceData {
        const Scene* scene;
        uint32_t instance;
    };
    // The back-face filter's view: mesh geometries are shared by their instances, so it finds
    // the instance from the hit's instance id.
    struct FilterData {
        const Scene* scene;
        const std::vector<uint32_t>* instance_of_geometry;
    };

  private:
    const Scene& scene_;
    RTCDevice device_ = nullptr;
    RTCScene top_ = nullptr;
    std::vector<RTCScene> mesh_scenes_;
    std::vector<uint32_t> instance_of_geometry_;  // top-level geometry id → scene instance
    std::vector<InstanceData> instance_data_;
    FilterData filter_data_;
};

}  // namespace glint
