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
    // A tessellated triangle before splitting, and where its grid of patch triangles is: cell
    // (i, j) (i steps along corner 1 − corner 0, j along corner 2 − corner 0, i + j < n) is
    // cells[first_cell + cell_index(n, i, j, upper)], a patch triangle (−1: none).
    struct Source {
        Vec3 corners[3];
        int n;
        uint32_t first_cell;
    };
    std::vector<Patch> patches;
    std::vector<Vec3> triangles;       // 3 corners per patch triangle
    std::vector<int32_t> front, back;  // per patch triangle: its patches (−1: none)
    std::vector<Source> sources;
    std::vector<int32_t> cells;
};

// The cells of a grid of n steps come row by row (j), each row's lower triangles (i, j),
// (i + 1, j), (i, j + 1) interleaved with its upper ones (i + 1, j), (i + 1, j + 1), (i, j + 1).
inline uint32_t cell_index(int n, int i, int j, bool upper) {
    return uint32_t(2 * (n * j - j * (j - 1) / 2) - j + 2 * i + (upper ? 1 : 0));
}

// The default patch size: 1/12 of the largest side of the scene's bounds.
float default_patch_size(const Scene& scene);

PatchMesh build_patch_mesh(const Scene& scene, float patch_size);

}  // namespace glint
