#include "scene/triangulate.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

float area(const std::vector<Vec3>& v, const std::vector<uint32_t>& tris) {
    float sum = 0.0f;
    for (size_t i = 0; i < tris.size(); i += 3)
        sum += 0.5f *
               glm::length(glm::cross(v[tris[i + 1]] - v[tris[i]], v[tris[i + 2]] - v[tris[i]]));
    return sum;
}

TEST(Triangulate, ConcavePolygonKeepsItsAreaAndWinding) {
    // An arrow (concave at the notch) of area 3.
    std::vector<Vec3> v = {Vec3(0, 0, 0), Vec3(2, 1, 0), Vec3(0, 3, 0), Vec3(1, 1.5f, 0)};
    Vec3 n = polygon_normal(v);
    std::vector<uint32_t> tris = triangulate_polygon(v, n);
    ASSERT_EQ(tris.size(), 6u);
    // Shoelace area of the polygon: 1.5 (fan triangulation from the notch would give more).
    EXPECT_NEAR(area(v, tris), 1.5f, 1e-5f);
    for (size_t i = 0; i < tris.size(); i += 3)
        EXPECT_GT(glm::dot(glm::cross(v[tris[i + 1]] - v[tris[i]], v[tris[i + 2]] - v[tris[i]]), n),
                  0.0f);
}

TEST(Triangulate, DegeneratePolygonStillGivesNMinusTwoTriangles) {
    std::vector<Vec3> v = {Vec3(0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0), Vec3(4, 0, 0)};
    EXPECT_EQ(triangulate_polygon(v, polygon_normal(v)).size(), 9u);
}

TEST(PolygonNormal, FollowsCounterClockwiseWinding) {
    std::vector<Vec3> v = {Vec3(0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
    EXPECT_EQ(polygon_normal(v), Vec3(0, 0, 1));
}

}  // namespace
}  // namespace glint
