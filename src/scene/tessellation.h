#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace glint {

struct SurfaceVertex {
    Vec3 position;  // object space
    Vec3 normal;    // object space, unit (the face normal where the mesh has none)
    Vec2 uv;
    Color color{1.0f};  // a colour per vertex (GL's gl_Color), or three values a shader wants
};

// One material's triangles of an instance (a rasterizer's draw call, a radiosity mesh's source):
// object-space vertices and indices.
struct TriangleBatch {
    int32_t material = 0;
    std::vector<SurfaceVertex> vertices;
    std::vector<uint32_t> indices;
};

// The triangles that stand for one instance where a renderer needs triangles, one batch per
// material. Meshes keep their vertex normals (faceted where they have none); spheres become 64 × 32
// (or sphere_columns × sphere_columns/2) latitude–longitude meshes with the ray tracer's uv
// convention; polygons are triangulated; boxes get six faces; an infinite plane becomes a 64 × 64
// grid reaching `extent` from the point nearest the eye. Splits every triangle into 4^levels by its
// edge midpoints (positions, normals and uvs interpolated), so that per-vertex effects such as
// vertex fog converge to per-pixel ones.
void subdivide(TriangleBatch& batch, int levels);

// `sphere_columns` sets a sphere's resolution (half as many rows).
std::vector<TriangleBatch> tessellate_instance(const Scene& scene, const Instance& instance,
                                               Vec3 eye_world, float extent,
                                               int sphere_columns = 64);

}  // namespace glint
