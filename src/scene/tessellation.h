#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace glint {

struct SurfaceVertex {
    Vec3 position;  // object space (world space once placed)
    Vec3 normal;    // unit (the face normal where the mesh has none)
    Vec2 uv;
    Color color{1.0f};   // a colour per vertex (GL's gl_Color), or three values a shader wants
    float alpha = 1.0f;  // the vertex colour's alpha
    Vec2 uv1{0.0f};      // the second set of texture coordinates
    Vec4 tangent{0.0f};  // xyz along +u, w = handedness; zero where the mesh has none
};

// A vertex at `position` whose other attributes are w.x·a + w.y·b + w.z·c (the normal
// renormalised, a's where the sum vanishes; the tangent's handedness a's).
SurfaceVertex blend_vertices(Vec3 position, const SurfaceVertex& a, const SurfaceVertex& b,
                             const SurfaceVertex& c, Vec3 w);

// One material's triangles of an instance (a rasterizer's draw call, a radiosity mesh's source):
// vertices (object space as tessellated, world space once placed) and indices.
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

// Moves an object-space batch into world space. Positions go through double precision and are
// rounded once, so a point where two meshes meet lands on the same float whichever transforms
// placed them — what keeps abutting meshes watertight in the rasterizer (float products of
// different matrices differ in the last bit, and a last bit is enough to open a pixel-wide
// crack). Normals stay unit; a mirroring transform is re-wound so that counter-clockwise stays
// the side the normal points to.
void place_in_world(TriangleBatch& batch, const Transform& world_from_object);

// `sphere_columns` sets a sphere's resolution (half as many rows).
std::vector<TriangleBatch> tessellate_instance(const Scene& scene, const Instance& instance,
                                               Vec3 eye_world, float extent,
                                               int sphere_columns = 64);

}  // namespace glint
