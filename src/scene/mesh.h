#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "core/math.h"

namespace glint {

// An indexed triangle mesh in object space. normals, uvs, uvs1, colors and tangents are either
// empty or one per position; face_materials is either empty (the instance's material) or one per
// triangle.
struct TriangleMesh {
    std::string name;
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;
    std::vector<Vec2> uvs;          // texture coordinate set 0
    std::vector<Vec2> uvs1;         // set 1
    std::vector<Vec4> colors;       // linear RGBA, multiplying the base colour (glTF's COLOR_0)
    std::vector<Vec4> tangents;     // xyz along +u, w = ±1: bitangent = w·(normal × tangent)
    std::vector<uint32_t> indices;  // three per triangle, counter-clockwise = front
    std::vector<int32_t> face_materials;

    size_t triangle_count() const { return indices.size() / 3; }

    Bounds3 triangle_bounds(size_t triangle) const {
        Bounds3 b;
        for (size_t k = 0; k < 3; ++k) b.grow(positions[indices[3 * triangle + k]]);
        return b;
    }

    Bounds3 bounds() const {
        Bounds3 b;
        for (Vec3 p : positions) b.grow(p);
        return b;
    }
};

}  // namespace glint
