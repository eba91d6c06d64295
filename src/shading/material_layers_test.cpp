#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "shading/material_bsdf.h"
#include "shading/sheen.h"

// glTF's layers over metallic-roughness (KHR_materials_clearcoat, sheen, specular) as make_bsdf
// builds them: energy, reciprocity, sampling against evaluation, and what each reduces to.

namespace glint {
namespace {

Vec3 direction_at(float cos_theta, float phi) {
    const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
    return Vec3(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
}

Material dielectric(Color base, float roughness) {
    Material m;
    m.metallic_roughness = true;
    m.base_color = base;
    m.metallic = 0.0f;
    m.roughness = roughness;
    return m;
}

struct LayeredCase {
    const char* name;
    Material material;
};

std::vector<LayeredCase> layered_materials() {
    Material coated = dielectric(Color(0.8f, 0.3f, 0.2f), 0.6f);
    coated.clearcoat.factor = 1.0f;
    coated.clearcoat.roughness = 0.3f;  // a peak the midpoint rule below resolves
    Material velvet = dielectric(Color(0.9f), 0.8f);
    velvet.sheen.color = Color(1.0f);
    velvet.sheen.roughness = 0.3f;
    Material tinted = dielectric(Color(0.9f), 0.3f);
    tinted.specular_layer.factor = 0.7f;
    tinted.specular_layer.color = Color(1.0f, 0.5f, 0.2f);
    Material all = velvet;
    all.clearcoat = coated.clearcoat;
    all.specular_layer = tinted.specular_layer;
    Material coated_metal = coated;
    coated_metal.metallic = 1.0f;
    coated_metal.base_color = Color(1.0f);
    return {{"clearcoat", coated},
            {"sheen", velvet},
            {"specular", tinted},
            {"all three", all},
            {"coated white metal", coated_metal}};
}

// ∫ f cos dωi for outgoing wo: by the BSDF's own sampling, and independently by the midpoint
// rule over the hemisphere with eval alone.
double sampled_albedo(const Bsdf& bsdf, Vec3 wo, int n, Rng& rng) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        BsdfSample s;
        if (bsdf.sample(wo, rng.next_float(), Vec2(rng.next_float(), rng.next_float()), s))
            sum += max_component(s.f) * std::fabs(glm::dot(s.wi, bsdf.frame.z)) / s.pdf;
    }
    return sum / n;
}

double integrated_albedo(const Bsdf& bsdf, Vec3 wo) {
    const int n_theta = 256, n_phi = 256;
    double sum = 0.0;
    for (int i = 0; i < n_theta; ++i)
        for (int j = 0; j < n_phi; ++j) {
            const float cos_i = (float(i) + 0.5f) / n_theta;
            const Vec3 wi = direction_at(cos_i, 2.0f * kPi * (float(j) + 0.5f) / n_phi);
            sum += double(max_component(bsdf.eval(wo, wi))) * cos_i;
        }
    return sum * (1.0 / n_theta) * (2.0 * kPi / n_phi);
}

const Vec3 kUp(0.0f, 0.0f, 1.0f);

TEST(MaterialLayers, EachLayerConservesEnergyAndSamplesWhatItEvaluates) {
    Rng rng(5, 6);
    for (const LayeredCase& c : layered_materials()) {
        const Bsdf bsdf = make_bsdf(c.material, SurfaceTexels{}, {kUp, kUp});
        for (float cos_o : {0.95f, 0.5f, 0.15f}) {
            SCOPED_TRACE(std::string(c.name) + ", cos θo = " + std::to_string(cos_o));
            const Vec3 wo = direction_at(cos_o, 0.4f);
            const double sampled = sampled_albedo(bsdf, wo, 40000, rng);
            const double integrated = integrated_albedo(bsdf, wo);
            EXPECT_LE(sampled, 1.02);
            EXPECT_NEAR(sampled, integrated, 0.03 * integrated + 0.005);
        }
    }
}

TEST(MaterialLayers, LayersAreReciprocal) {
    Rng rng(7, 8);
    for (const LayeredCase& c : layered_materials()) {
        const Bsdf bsdf = make_bsdf(c.material, SurfaceTexels{}, {kUp, kUp});
        for (int i = 0; i < 32; ++i) {
            const Vec3 a = direction_at(0.05f + 0.95f * rng.next_float(), 6.0f * rng.next_float());
            const Vec3 b = direction_at(0.05f + 0.95f * rng.next_float(), 6.0f * rng.next_float());
            const Color ab = bsdf.eval(a, b), ba = bsdf.eval(b, a);
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(ab[k], ba[k], 1e-4f * (1.0f + ab[k])) << c.name;
        }
    }
}

// Off layers change nothing; specular 0 leaves the diffuse base alone, unreflected.
TEST(MaterialLayers, LayersReduceToTheBase) {
    const Material plain = dielectric(Color(0.6f, 0.4f, 0.2f), 0.5f);
    Material off = plain;
    off.clearcoat.roughness = 0.3f;  // factor 0
    off.sheen.roughness = 0.5f;      // colour 0
    Material unreflective = plain;
    unreflective.specular_layer.factor = 0.0f;
    const Bsdf a = make_bsdf(plain, SurfaceTexels{}, {kUp, kUp});
    const Bsdf b = make_bsdf(off, SurfaceTexels{}, {kUp, kUp});
    const Bsdf lambert = make_bsdf(unreflective, SurfaceTexels{}, {kUp, kUp});
    EXPECT_EQ(a.count, b.count);
    Rng rng(1, 2);
    for (int i = 0; i < 32; ++i) {
        const Vec3 wo = direction_at(0.05f + 0.95f * rng.next_float(), 6.0f * rng.next_float());
        const Vec3 wi = direction_at(0.05f + 0.95f * rng.next_float(), 6.0f * rng.next_float());
        EXPECT_EQ(a.eval(wo, wi), b.eval(wo, wi));
        const Color f = lambert.eval(wo, wi);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[k], plain.base_color[k] / kPi, 1e-6f);
    }
}

// A clear coat over black reflects what a smooth interface of index 1.5 does: 4% at normal
// incidence, more towards grazing; with its normal tilted, its highlight moves with it.
TEST(MaterialLayers, ClearcoatReflectsLikeGlassAboutItsOwnNormal) {
    Material coated = dielectric(Color(0.0f), 1.0f);
    coated.clearcoat.factor = 1.0f;
    coated.clearcoat.roughness = 0.05f;
    coated.specular_layer.factor = 0.0f;  // only the coat reflects
    Rng rng(3, 3);
    const Bsdf flat = make_bsdf(coated, SurfaceTexels{}, {kUp, kUp});
    EXPECT_NEAR(sampled_albedo(flat, kUp, 20000, rng), 0.04, 0.004);
    EXPECT_GT(sampled_albedo(flat, direction_at(0.2f, 0.0f), 20000, rng), 0.1);

    const Vec3 tilted = glm::normalize(Vec3(0.3f, 0.0f, 1.0f));
    const Bsdf turned = make_bsdf(coated, SurfaceTexels{}, {kUp, tilted});
    const Vec3 wo = glm::normalize(Vec3(-0.2f, 0.1f, 1.0f));
    const Vec3 mirror_about_coat = glm::reflect(-wo, tilted);
    const Vec3 mirror_about_shading = glm::reflect(-wo, kUp);
    EXPECT_GT(max_component(turned.eval(wo, mirror_about_coat)),
              100.0f * max_component(turned.eval(wo, mirror_about_shading)));
}

// The sheen table against a direct integration of D·V·cos (where E ≤ 1, the lobe unbounded).
TEST(MaterialLayers, SheenAlbedoTableMatchesItsIntegral) {
    for (float roughness : {0.3f, 0.5f, 1.0f})
        for (float cos_o : {0.3f, 0.6f, 0.9f}) {
            const Vec3 wo = direction_at(cos_o, 0.0f);
            const int n = 400;
            double sum = 0.0;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    const float cos_i = (float(i) + 0.5f) / n;
                    const Vec3 wi = direction_at(cos_i, 2.0f * kPi * (float(j) + 0.5f) / n);
                    sum += double(sheen_value(roughness * roughness, wo, wi)) * cos_i;
                }
            const double integral = sum * (1.0 / n) * (2.0 * kPi / n);
            EXPECT_NEAR(sheen_albedo(cos_o, roughness), integral, 0.02 * integral + 0.003)
                << roughness << " " << cos_o;
        }
}

// On a black base the sheen is all there is: white fibres reflect at most what arrives, and
// more towards grazing (the rim light of velvet).
TEST(MaterialLayers, SheenOnBlackIsARimThatNeverCreatesEnergy) {
    Material velvet = dielectric(Color(0.0f), 1.0f);
    velvet.specular_layer.factor = 0.0f;
    velvet.sheen.color = Color(1.0f);
    velvet.sheen.roughness = 0.4f;
    const Bsdf bsdf = make_bsdf(velvet, SurfaceTexels{}, {kUp, kUp});
    double previous = 0.0;
    for (float cos_o : {0.9f, 0.5f, 0.2f, 0.05f}) {
        const double albedo = integrated_albedo(bsdf, direction_at(cos_o, 0.0f));
        EXPECT_LE(albedo, 1.01) << cos_o;
        EXPECT_GT(albedo, previous) << cos_o;
        previous = albedo;
    }
}

}  // namespace
}  // namespace glint
