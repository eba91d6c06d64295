#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"
#include "scene/scene.h"

namespace glint {

// A radiosity element: a world-space triangle that reflects diffusely and may emit, with one
// radiance for all of it. A two-sided surface gets two patches, one per side, which see
// different halves of the world (a wall between two rooms).
struct Patch {
    Vec3 corners[3];  // counter-clockwise seen from the side the patch faces
    Vec3 centroid;
    Vec3 normal;  // unit: the side the patch faces
    float area;
    Color reflectance;  // diffuse albedo, below 1
    Color emission;     // emitted radiance
    int32_t material;
    uint32_t triangle;  // the mesh triangle it lies on (PatchMesh::triangles)
    bool back;          // the patch of the triangle's back side
};

// The scene cut into patches: every finite shape tessellated (as for the rasterizer, spheres
// coarser), and each triangle split into n² similar triangles, n = ⌈longest edge / patch size⌉,
// so that patches are at most `patch_size` across. `triangles` are the front sides once
// (three corners each): what rays are traced against, for visibility and for looking up the
// solution. Infinite planes are cut to the square of the other objects' extent around them.
struct PatchMesh {
    std::vector<Patch> patches;
    std::vector<Vec3> triangles;       // 3 corners per mesh triangle
    std::vector<int32_t> front, back;  // per mesh triangle: its patches (−1: none)
};

// The default patch size: 1/12 of the largest side of the scene's bounds.
float default_patch_size(const Scene& scene);

PatchMesh build_patch_mesh(const Scene& scene, float patch_size);

}  // namespace glint
