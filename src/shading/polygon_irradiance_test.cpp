#include "shading/polygon_irradiance.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

// ∫ cos θ dω by quadrature over the triangle's area: Σ cos θ_p · cos θ_light / r² dA over a fine
// barycentric grid, counting only the part above p's horizon.
double quadrature(Vec3 p, Vec3 n, const Vec3 t[3]) {
    const glm::dvec3 a(t[0]), e1 = glm::dvec3(t[1]) - a, e2 = glm::dvec3(t[2]) - a;
    const glm::dvec3 cross = glm::cross(e1, e2);
    const double area = 0.5 * glm::length(cross);
    const glm::dvec3 light_normal = glm::normalize(cross);
    constexpr int kSteps = 600;
    double sum = 0.0;
    int cells = 0;
    for (int i = 0; i < kSteps; ++i)
        for (int j = 0; i + j < kSteps; ++j) {
            // Cell centres of the grid's upright triangles and, but for the last row, the inverted
            // ones: each of the kSteps² cells once.
            for (int flip = 0; flip < 2; ++flip) {
                if (flip && i + j + 1 >= kSteps) continue;
                const double u = (i + (flip ? 2.0 : 1.0) / 3.0) / kSteps,
                             v = (j + (flip ? 2.0 : 1.0) / 3.0) / kSteps;
                const glm::dvec3 q = a + u * e1 + v * e2;
                const glm::dvec3 d = q - glm::dvec3(p);
                const double r2 = glm::dot(d, d), r = std::sqrt(r2);
                const double cos_p = glm::dot(d, glm::dvec3(n)) / r;
                const double cos_l = std::abs(glm::dot(d, light_normal)) / r;
                if (cos_p > 0.0) sum += cos_p * cos_l / r2;
                ++cells;
            }
        }
    return sum * area / cells;
}

TEST(PolygonIrradiance, EqualsQuadratureAboveAcrossAndBelowTheHorizon) {
    const Vec3 p(0.2f, 0.0f, -0.1f), n(0.0f, 1.0f, 0.0f);
    const Vec3 triangles[][3] = {
        {{-1, 1, -1}, {1, 1, -1}, {0, 1.5f, 1}},                // above, tilted
        {{-1, 0.5f, 1}, {2, -0.7f, 0.5f}, {0, 1, -2}},          // across the horizon
        {{-1, -1, 1}, {1, -1, 1}, {0, -0.2f, -1}},              // wholly below
        {{3, 0.05f, 0}, {3, 0.05f, 0.2f}, {3.1f, 0.3f, 0.1f}},  // small, far, grazing
    };
    for (const auto& t : triangles) {
        const double expected = quadrature(p, n, t);
        EXPECT_NEAR(polygon_cosine_integral(p, n, t, 3), expected, 2e-3 * expected + 1e-6);
    }
    // Either winding.
    const Vec3 reversed[3] = {triangles[0][2], triangles[0][1], triangles[0][0]};
    EXPECT_FLOAT_EQ(polygon_cosine_integral(p, n, reversed, 3),
                    polygon_cosine_integral(p, n, triangles[0], 3));
}

// A polygon that fills the whole upper hemisphere (a huge square just above p) gives π, the
// cosine's integral over the hemisphere.
TEST(PolygonIrradiance, AnInfiniteCeilingGivesPi) {
    const Vec3 square[4] = {{-1e4f, 1, -1e4f}, {1e4f, 1, -1e4f}, {1e4f, 1, 1e4f}, {-1e4f, 1, 1e4f}};
    EXPECT_NEAR(polygon_cosine_integral(Vec3(0.0f), Vec3(0, 1, 0), square, 4), kPi, 1e-3);
}

}  // namespace
}  // namespace glint
