#include "scene/t_junctions.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace glint {
namespace {

TriangleBatch quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
    TriangleBatch batch;
    for (Vec3 p : {a, b, c, d}) batch.vertices.push_back({p, Vec3(0, 0, 1), Vec2(p), Color(1.0f)});
    batch.indices = {0, 1, 2, 0, 2, 3};
    return batch;
}

// Twice the signed area of each triangle, seen down +z, summed; and whether any is clockwise.
float doubled_area(const TriangleBatch& b, bool& clockwise) {
    float sum = 0.0f;
    for (size_t i = 0; i < b.indices.size(); i += 3) {
        const Vec3 p = b.vertices[b.indices[i]].position, q = b.vertices[b.indices[i + 1]].position,
                   r = b.vertices[b.indices[i + 2]].position;
        const float area = glm::cross(q - p, r - p).z;
        clockwise = clockwise || area < 0.0f;
        sum += area;
    }
    return sum;
}

bool has_corner(const TriangleBatch& b, Vec3 p) {
    for (uint32_t i : b.indices)
        if (b.vertices[i].position == p) return true;
    return false;
}

TEST(TJunctions, ACornerOnAnotherMeshsEdgeBecomesACornerOfThatEdge) {
    // A wall segment 0..2 × 0..3 and, beside it, a lintel 2..3 × 2..3: the lintel's corner
    // (2, 2) lies inside the wall's right edge.
    TriangleBatch wall = quad({0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0});
    TriangleBatch lintel = quad({2, 2, 0}, {3, 2, 0}, {3, 3, 0}, {2, 3, 0});
    TriangleBatch far_away = quad({10, 0, 0}, {11, 0, 0}, {11, 1, 0}, {10, 1, 0});
    const TriangleBatch lintel_before = lintel, far_before = far_away;
    EXPECT_EQ(split_t_junctions({&wall, &lintel, &far_away}), 1u);
    EXPECT_TRUE(has_corner(wall, {2, 2, 0}));
    bool clockwise = false;
    EXPECT_FLOAT_EQ(doubled_area(wall, clockwise), 12.0f);  // the same surface, still wound
    EXPECT_FALSE(clockwise);                                // counter-clockwise
    EXPECT_EQ(wall.indices.size(), 3u * (1 + 4));           // one triangle kept, one fanned
    // The inserted corner's attributes are the edge's, interpolated.
    for (const SurfaceVertex& v : wall.vertices) {
        if (v.position == Vec3(2, 2, 0)) {
            EXPECT_EQ(v.uv, Vec2(2, 2));
        }
    }
    EXPECT_EQ(lintel.indices, lintel_before.indices);  // no corner of the wall inside its edges
    EXPECT_EQ(far_away.indices, far_before.indices);
}

TEST(TJunctions, MeshesThatShareWholeEdgesOrOneCornerAreLeftAlone) {
    TriangleBatch a = quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
    TriangleBatch b = quad({1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0});  // shares a's right edge
    TriangleBatch c = quad({2, 1, 0}, {3, 1, 0}, {3, 2, 0}, {2, 2, 0});  // touches b at a corner
    EXPECT_EQ(split_t_junctions({&a, &b, &c}), 0u);
    EXPECT_EQ(a.indices.size() + b.indices.size() + c.indices.size(), 18u);
}

// Found by fuzzing a level: a wall a million units tall took in the corners of everything
// within 1e-5 of its height of its edges, and its faces were pulled out of their plane to meet
// them. Only corners within float rounding of an edge lie on it, however long the edge.
TEST(TJunctions, ALongEdgeTakesInOnlyCornersThatAreOnIt) {
    const float tall = 1e6f;
    TriangleBatch wall = quad({0, 0, 0}, {1, 0, 0}, {1, tall, 0}, {0, tall, 0});
    // A box corner 0.5 beside the wall's right edge, and one that is on it (at y = 2).
    TriangleBatch beside = quad({1.5f, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1.5f, 2, 0});
    TriangleBatch touching = quad({1, 2, 0}, {2, 2, 0}, {2, 3, 0}, {1, 3, 0});
    EXPECT_EQ(split_t_junctions({&wall, &beside}), 0u);
    EXPECT_EQ(wall.indices.size(), 6u);
    EXPECT_EQ(split_t_junctions({&wall, &touching}), 1u);
    EXPECT_TRUE(has_corner(wall, Vec3(1, 2, 0)));
    EXPECT_TRUE(has_corner(wall, Vec3(1, 3, 0)));
    for (const SurfaceVertex& v : wall.vertices) EXPECT_EQ(v.position.z, 0.0f);  // in its plane
    bool clockwise = false;
    EXPECT_FLOAT_EQ(doubled_area(wall, clockwise), 2.0f * tall);
    EXPECT_FALSE(clockwise);
}

}  // namespace
}  // namespace glint
