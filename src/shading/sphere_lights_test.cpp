#include "shading/sphere_lights.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/rng.h"
#include "shading/environment_light.h"
#include "shading/light_sampler.h"

// Emissive spheres are lights: the irradiance next-event estimation gets from one (an ellipsoid,
// stretched by its transform) matches what cosine-weighted rays that hit it see.

namespace glint {
namespace {

TEST(SphereLights, NextEventIrradianceMatchesRaysThatHitAStretchedSphere) {
    Scene scene;
    Material lamp;
    lamp.emission = Color(2.0f, 1.0f, 0.5f);
    const int32_t material = scene.add_material(lamp);
    scene.spheres.push_back(Sphere{Vec3(0.0f), 1.0f});
    Instance inst;
    inst.kind = ShapeKind::kSphere;
    inst.shape = 0;
    inst.material = material;
    inst.world_from_object = Transform::from_matrix(
        glm::scale(glm::translate(Mat4(1.0f), Vec3(0.5f, 3.0f, 0.0f)), Vec3(2.0f, 0.5f, 1.0f)));
    scene.instances.push_back(inst);
    const std::vector<EmissiveSphere> spheres = collect_emissive_spheres(scene);
    ASSERT_EQ(spheres.size(), 1u);
    EnvironmentLight environment(scene);
    LightSampler lights(scene, {}, spheres, environment);

    const Vec3 p(0.3f, 0.0f, 0.2f);  // on a floor facing +y
    const int n = 200000;
    Rng rng(5, 0);
    double nee = 0.0, nee2 = 0.0;
    for (int i = 0; i < n; ++i) {
        LightArrival a;
        double e = 0.0;
        if (lights.sample_arrival(p, rng.next_float(), Vec2(rng.next_float(), rng.next_float()), a))
            e = a.radiance.x * std::max(0.0f, a.wi.y) / a.pdf;
        nee += e;
        nee2 += e * e;
    }
    // Cosine-weighted directions: E = π·L·P(hit).
    const Mat4 object_from_world = glm::inverse(inst.world_from_object.matrix);
    int hits = 0;
    for (int i = 0; i < n; ++i) {
        Vec3 d = sample_cosine_hemisphere(Vec2(rng.next_float(), rng.next_float()));
        d = Vec3(d.x, d.z, d.y);  // about +y
        Vec3 o = Vec3(object_from_world * Vec4(p, 1.0f)),
             v = Vec3(object_from_world * Vec4(d, 0.0f));
        float b = glm::dot(o, v), a = glm::dot(v, v), c = glm::dot(o, o) - 1.0f;
        float disc = b * b - a * c;
        hits += disc > 0.0f && (-b + std::sqrt(disc)) > 0.0f;
    }
    const double mean = nee / n, error = std::sqrt((nee2 / n - mean * mean) / n);
    const double pi_p = kPi * double(hits) / n;
    const double reference = 2.0 * pi_p,
                 reference_error = 2.0 * kPi * std::sqrt(pi_p / kPi * (1 - pi_p / kPi) / n);
    EXPECT_NEAR(mean, reference, 4.0 * std::hypot(error, reference_error));
    EXPECT_LT(error, 0.01 * mean);
    EXPECT_GT(mean, 0.05);
}

}  // namespace
}  // namespace glint
