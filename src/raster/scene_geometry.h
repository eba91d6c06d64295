#pragma once

#include <cstdint>
#include <vector>

#include "raster/shader.h"
#include "scene/scene.h"

namespace glint {

// One draw call's worth of triangles: object-space vertices and indices, and their material.
struct RasterBatch {
    int32_t material = 0;
    std::vector<VertexInput> vertices;
    std::vector<uint32_t> indices;
};

// The triangles the rasterizer draws for one instance, one batch per material. Meshes keep their
// vertex normals (faceted where they have none); spheres become 64 × 32 (or sphere_columns ×
// sphere_columns/2) latitude–longitude meshes with the ray tracer's uv convention; polygons are
// triangulated; boxes get six faces; an infinite plane becomes a 64 × 64 grid reaching `extent`
// from the point nearest the eye. Splits every triangle into 4^levels by its edge midpoints
// (positions, normals and uvs interpolated), so that per-vertex effects such as vertex fog converge
// to per-pixel ones.
void subdivide(RasterBatch& batch, int levels);

// `sphere_columns` sets a sphere's resolution (half as many rows).
std::vector<RasterBatch> tessellate_instance(const Scene& scene, const Instance& instance,
                                             Vec3 eye_world, float extent, int sphere_columns = 64);

}  // namespace glint
