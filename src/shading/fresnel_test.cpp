#include "shading/fresnel.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

TEST(Fresnel, NormalIncidenceAndGrazing) {
    // ((n1 − n2)/(n1 + n2))² = 0.04 for glass.
    EXPECT_NEAR(fresnel_dielectric(1.0f, 1.0f / 1.5f), 0.04f, 1e-6f);
    EXPECT_NEAR(fresnel_dielectric(1e-6f, 1.0f / 1.5f), 1.0f, 1e-3f);
}

TEST(Refraction, ObeysSnellsLaw) {
    Vec3 n(0, 1, 0);
    for (float degrees : {5.0f, 30.0f, 60.0f, 85.0f}) {
        float theta = glm::radians(degrees);
        Vec3 incident(std::sin(theta), -std::cos(theta), 0.0f);
        Vec3 refracted;
        ASSERT_TRUE(refract_direction(incident, n, 1.0f / 1.5f, refracted));
        // n1·sinθi = n2·sinθt, and the refracted ray stays in the plane of incidence.
        EXPECT_NEAR(std::sin(theta), 1.5f * refracted.x, 1e-6f);
        EXPECT_LT(refracted.y, 0.0f);
        EXPECT_FLOAT_EQ(refracted.z, 0.0f);
        EXPECT_NEAR(glm::length(refracted), 1.0f, 1e-6f);
    }
}

TEST(Refraction, ThroughAParallelSlabTheDirectionIsRestored) {
    Vec3 incident = glm::normalize(Vec3(0.6f, -0.8f, 0.1f));
    Vec3 inside, outside;
    ASSERT_TRUE(refract_direction(incident, Vec3(0, 1, 0), 1.0f / 1.5f, inside));
    ASSERT_TRUE(refract_direction(inside, Vec3(0, 1, 0), 1.5f,
                                  outside));  // leaving through the bottom face
    EXPECT_NEAR(outside.x, incident.x, 1e-6f);
    EXPECT_NEAR(outside.y, incident.y, 1e-6f);
    EXPECT_NEAR(outside.z, incident.z, 1e-6f);
}

TEST(Refraction, TotalInternalReflectionAboveTheCriticalAngle) {
    float critical = std::asin(1.0f / 1.5f);  // 41.8°
    Vec3 n(0, 1, 0);                          // glass below, air above, the ray inside going up
    Vec3 refracted;
    for (float delta : {-0.01f, 0.01f}) {
        float theta = critical + delta;
        Vec3 incident(std::sin(theta), std::cos(theta), 0.0f);
        bool refracts = refract_direction(incident, -n, 1.5f, refracted);
        EXPECT_EQ(refracts, delta < 0.0f);
        EXPECT_EQ(fresnel_dielectric(std::cos(theta), 1.5f) == 1.0f, delta > 0.0f);
    }
}

}  // namespace
}  // namespace glint
