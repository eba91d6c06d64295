#include "accel/intersect.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "core/rng.h"
#include "support/bumpy_torus.h"

namespace glint {
namespace {

Ray ray(Vec3 o, Vec3 d) { return Ray{o, d, 0.0f, kInfinity}; }

TEST(IntersectTriangle, HitsInsideWithBarycentrics) {
    ShapeHit hit;
    ASSERT_TRUE(intersect_triangle(ray(Vec3(0.25f, 0.25f, 1), Vec3(0, 0, -1)), Vec3(0, 0, 0),
                                   Vec3(1, 0, 0), Vec3(0, 1, 0), hit));
    EXPECT_FLOAT_EQ(hit.t, 1.0f);
    EXPECT_FLOAT_EQ(hit.uv.x, 0.25f);
    EXPECT_FLOAT_EQ(hit.uv.y, 0.25f);
    EXPECT_GT(hit.geometric_normal.z, 0.0f);  // counter-clockwise seen from +z
}

TEST(IntersectTriangle, MissesOutsideAndBehind) {
    ShapeHit hit;
    EXPECT_FALSE(intersect_triangle(ray(Vec3(0.6f, 0.6f, 1), Vec3(0, 0, -1)), Vec3(0),
                                    Vec3(1, 0, 0), Vec3(0, 1, 0), hit));
    EXPECT_FALSE(intersect_triangle(ray(Vec3(0.2f, 0.2f, 1), Vec3(0, 0, 1)), Vec3(0), Vec3(1, 0, 0),
                                    Vec3(0, 1, 0), hit));
}

TEST(IntersectTriangle, SharedEdgeLetsNoRayThrough) {
    // Two triangles of a quad; rays along the diagonal must hit one of them.
    Vec3 a(0, 0, 0), b(1, 0, 0), c(1, 1, 0), d(0, 1, 0);
    for (int i = 1; i < 100; ++i) {
        float s = float(i) / 100.0f;
        Ray r = ray(Vec3(s, s, 1), Vec3(0, 0, -1));
        ShapeHit h;
        EXPECT_TRUE(intersect_triangle(r, a, b, c, h) || intersect_triangle(r, a, c, d, h)) << s;
    }
}

TEST(IntersectSphere, HitsNearSideFromOutsideAndFarSideFromInside) {
    Sphere s{Vec3(0, 0, -5), 1.0f};
    ShapeHit hit;
    ASSERT_TRUE(intersect_sphere(ray(Vec3(0), Vec3(0, 0, -1)), s, hit));
    EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
    ASSERT_TRUE(intersect_sphere(ray(Vec3(0, 0, -5), Vec3(0, 0, -1)), s, hit));
    EXPECT_NEAR(hit.t, 1.0f, 1e-5f);
    EXPECT_FALSE(intersect_sphere(ray(Vec3(0, 2, 0), Vec3(0, 0, -1)), s, hit));
}

TEST(IntersectSphere, UnnormalisedDirectionKeepsTheParameter) {
    Sphere s{Vec3(0, 0, -5), 1.0f};
    ShapeHit hit;
    ASSERT_TRUE(intersect_sphere(ray(Vec3(0), Vec3(0, 0, -2)), s, hit));
    EXPECT_NEAR(hit.t, 2.0f, 1e-5f);
}

TEST(IntersectSphere, FarAwaySmallSphereIsStillAccurate) {
    // The naive quadratic loses every digit here; the stable form keeps t to float precision.
    Sphere s{Vec3(0, 0, -1e4f), 0.01f};
    ShapeHit hit;
    ASSERT_TRUE(intersect_sphere(ray(Vec3(0), Vec3(0, 0, -1)), s, hit));
    EXPECT_NEAR(hit.t, 1e4f - 0.01f, 2e-3f);
}

TEST(IntersectPlane, FollowsTheFormula) {
    Plane p{Vec3(0, -1, 0), Vec3(0, 1, 0)};
    ShapeHit hit;
    Vec3 d = glm::normalize(Vec3(0, -1, -1));
    ASSERT_TRUE(intersect_plane(ray(Vec3(0), d), p, hit));
    EXPECT_NEAR(hit.t, std::sqrt(2.0f), 1e-5f);  // t = ((P1 − e)·n)/(d·n)
    EXPECT_FALSE(intersect_plane(ray(Vec3(0), Vec3(1, 0, 0)), p, hit));  // parallel
}

TEST(IntersectPolygon, ConcavePolygonUsesEvenOddRule) {
    // An L shape in z = 0: the notch at (1.5, 1.5) is outside.
    std::vector<Vec3> v = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0),
                           Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0, 2, 0)};
    Polygon poly{0, uint32_t(v.size()), Vec3(0, 0, 1)};
    ShapeHit hit;
    EXPECT_TRUE(intersect_polygon(ray(Vec3(0.5f, 1.5f, 1), Vec3(0, 0, -1)), poly, v.data(), hit));
    EXPECT_TRUE(intersect_polygon(ray(Vec3(1.5f, 0.5f, 1), Vec3(0, 0, -1)), poly, v.data(), hit));
    EXPECT_FALSE(intersect_polygon(ray(Vec3(1.5f, 1.5f, 1), Vec3(0, 0, -1)), poly, v.data(), hit));
    EXPECT_FALSE(intersect_polygon(ray(Vec3(2.5f, 0.5f, 1), Vec3(0, 0, -1)), poly, v.data(), hit));
}

TEST(IntersectBox, EntryFaceFromOutsideExitFaceFromInside) {
    Box b{Vec3(-1), Vec3(1)};
    ShapeHit hit;
    ASSERT_TRUE(intersect_box(ray(Vec3(0, 0, 5), Vec3(0, 0, -1)), b, hit));
    EXPECT_NEAR(hit.t, 4.0f, 1e-6f);
    EXPECT_EQ(hit.geometric_normal, Vec3(0, 0, 1));
    ASSERT_TRUE(intersect_box(ray(Vec3(0), Vec3(1, 0, 0)), b, hit));
    EXPECT_NEAR(hit.t, 1.0f, 1e-6f);
    EXPECT_EQ(hit.geometric_normal, Vec3(1, 0, 0));
    EXPECT_FALSE(intersect_box(ray(Vec3(0, 3, 5), Vec3(0, 0, -1)), b, hit));
}

TEST(IntersectBox, AxisParallelRayInAFacePlaneDoesNotProduceNaN) {
    Box b{Vec3(-1), Vec3(1)};
    ShapeHit hit;
    bool found = intersect_box(ray(Vec3(-5, 1, 0), Vec3(1, 0, 0)), b, hit);
    if (found) {
        EXPECT_TRUE(std::isfinite(hit.t));
    }
}

TEST(IntersectTriangle, EdgesAndVerticesCountAsHits) {
    Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    for (Vec3 target : {a, b, c, Vec3(0.5f, 0, 0), Vec3(0, 0.5f, 0), Vec3(0.5f, 0.5f, 0)}) {
        ShapeHit hit;
        EXPECT_TRUE(intersect_triangle(ray(target + Vec3(0, 0, 1), Vec3(0, 0, -1)), a, b, c, hit))
            << target.x << "," << target.y;
    }
}

TEST(IntersectTriangle, DegenerateTrianglesAreNeverHit) {
    ShapeHit hit;
    // Zero area: a repeated corner, and three corners on a line.
    EXPECT_FALSE(intersect_triangle(ray(Vec3(0, 0, 1), Vec3(0, 0, -1)), Vec3(0), Vec3(0),
                                    Vec3(1, 0, 0), hit));
    EXPECT_FALSE(intersect_triangle(ray(Vec3(0.5f, 0, 1), Vec3(0, 0, -1)), Vec3(0), Vec3(1, 0, 0),
                                    Vec3(2, 0, 0), hit));
}

TEST(IntersectTriangle, GrazingRayInThePlaneMisses) {
    ShapeHit hit;
    EXPECT_FALSE(intersect_triangle(ray(Vec3(-1, 0.25f, 0), Vec3(1, 0, 0)), Vec3(0), Vec3(1, 0, 0),
                                    Vec3(0, 1, 0), hit));
}

TEST(IntersectSphere, GrazingRayTouchesOnce) {
    Sphere s{Vec3(0), 1.0f};
    ShapeHit hit;
    if (intersect_sphere(ray(Vec3(-5, 1, 0), Vec3(1, 0, 0)), s, hit)) {
        EXPECT_NEAR(hit.t, 5.0f, 1e-2f);
    }
    EXPECT_FALSE(intersect_sphere(ray(Vec3(-5, 1.001f, 0), Vec3(1, 0, 0)), s, hit));
}

TEST(Intersect, RandomInputsNeverReturnNaN) {
    Rng rng(5, 5);
    auto random_vec = [&](float scale) {
        return Vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f) *
               scale;
    };
    Sphere sphere{Vec3(0.1f, 0.2f, 0.3f), 0.7f};
    Box box{Vec3(-0.5f), Vec3(0.4f)};
    Plane plane{Vec3(0), glm::normalize(Vec3(1, 2, 3))};
    for (int i = 0; i < 100000; ++i) {
        // Include axis-aligned and zero direction components, which make infinities in 1/d.
        Vec3 d = random_vec(2.0f);
        if (i % 4 == 0) d.x = 0.0f;
        if (i % 8 == 0) d.y = 0.0f;
        if (glm::length(d) == 0.0f) continue;
        Ray r = ray(random_vec(4.0f), d);
        ShapeHit hit;
        auto check = [&](bool found) {
            if (!found) return;
            ASSERT_TRUE(std::isfinite(hit.t));
            ASSERT_TRUE(is_finite(hit.geometric_normal));
            ASSERT_TRUE(std::isfinite(hit.uv.x) && std::isfinite(hit.uv.y));
        };
        check(intersect_sphere(r, sphere, hit));
        check(intersect_box(r, box, hit));
        check(intersect_plane(r, plane, hit));
        check(intersect_triangle(r, random_vec(2.0f), random_vec(2.0f), random_vec(2.0f), hit));
    }
}

// Rays aimed exactly at the vertices and edge midpoints of a closed mesh, from outside it, must
// all hit it: with a non-watertight test some slip between the triangles meeting there. Only
// rays that enter the surface count: a ray through a silhouette edge (one neighbour facing it,
// one facing away) merely touches the surface, and missing it is right.
TEST(IntersectTriangle, ClosedMeshIsWatertightAtSharedEdgesAndVertices) {
    TriangleMesh mesh = make_bumpy_torus(64, 32);
    std::vector<std::vector<uint32_t>> around_vertex(mesh.positions.size());
    std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> around_edge;
    for (uint32_t t = 0; t < mesh.triangle_count(); ++t)
        for (int k = 0; k < 3; ++k) {
            uint32_t a = mesh.indices[3 * t + k], b = mesh.indices[3 * t + (k + 1) % 3];
            around_vertex[a].push_back(t);
            around_edge[{std::min(a, b), std::max(a, b)}].push_back(t);
        }
    auto corner = [&](uint32_t t, int k) { return mesh.positions[mesh.indices[3 * t + k]]; };
    auto faces = [&](uint32_t t, Vec3 d) {
        return glm::dot(glm::cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0)), d) <
               0.0f;
    };
    Rng rng(11, 3);
    int missed = 0, rays = 0;
    auto shoot = [&](Vec3 target, const std::vector<uint32_t>& neighbours) {
        float z = 1.0f - 2.0f * rng.next_float(), phi = 2.0f * kPi * rng.next_float();
        float s = std::sqrt(1.0f - z * z);
        Vec3 origin = 5.0f * Vec3(s * std::cos(phi), s * std::sin(phi), z);
        Vec3 d = target - origin;
        for (uint32_t t : neighbours)
            if (!faces(t, d)) return;
        WatertightRay w(Ray{origin, d, 0.0f, 1.0f + 1e-4f});
        bool hit_any = false;
        for (uint32_t t = 0; t < mesh.triangle_count() && !hit_any; ++t) {
            ShapeHit hit;
            hit_any = intersect_triangle(w, corner(t, 0), corner(t, 1), corner(t, 2), hit);
        }
        ++rays;
        missed += !hit_any;
    };
    for (uint32_t v = 0; v < mesh.positions.size(); ++v) shoot(mesh.positions[v], around_vertex[v]);
    for (const auto& [edge, neighbours] : around_edge)
        shoot(0.5f * (mesh.positions[edge.first] + mesh.positions[edge.second]), neighbours);
    EXPECT_GT(rays, 2000);
    EXPECT_EQ(missed, 0) << "of " << rays << " rays";
}
}  // namespace
}  // namespace glint
