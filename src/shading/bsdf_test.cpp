#include "shading/bsdf.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "shading/material_bsdf.h"

namespace glint {
namespace {

struct NamedLobe {
    std::string name;
    Lobe lobe;
};

std::vector<NamedLobe> rough_lobes() {
    std::vector<NamedLobe> out;
    out.push_back({"lambert", Lobe{LobeType::kLambert, Color(0.9f, 0.5f, 0.2f)}});
    Lobe coated{LobeType::kLambert, Color(1.0f)};
    coated.coat_eta = 1.5f;
    out.push_back({"coated lambert", coated});
    for (float alpha : {0.1f, 0.3f, 0.8f}) {
        std::string a = " α=" + std::to_string(alpha);
        Lobe glossy{LobeType::kGgxReflection, Color(1.0f)};
        glossy.alpha = alpha;
        out.push_back({"ggx constant" + a, glossy});
        Lobe metal = glossy;
        metal.fresnel = FresnelType::kSchlick;
        metal.color = Color(0.95f, 0.64f, 0.54f);
        out.push_back({"ggx schlick" + a, metal});
        Lobe coat = glossy;
        coat.fresnel = FresnelType::kDielectric;
        out.push_back({"ggx dielectric coat" + a, coat});
    }
    // Refraction narrows the lobe by about 1/η: below α = 0.2 the chi-square test's numerical
    // integration of the pdf no longer resolves the transmitted peak.
    for (float alpha : {0.2f, 0.5f, 0.8f}) {
        Lobe glass{LobeType::kRoughDielectric, Color(1.0f)};
        glass.alpha = alpha;
        glass.eta = 1.5f;
        out.push_back({"rough dielectric α=" + std::to_string(alpha), glass});
    }
    return out;
}

Vec3 direction_at(float cos_theta, float phi) {
    float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
    return Vec3(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
}

// Monte Carlo albedo ∫ f·|cos| dωi by the lobe's own sampling, with its standard error.
std::pair<double, double> sampled_albedo(const Lobe& lobe, Vec3 wo, int n, TransportMode mode) {
    Rng rng(7, 11);
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
        LobeSample s;
        double value = 0.0;
        if (lobe_sample(lobe, wo, rng.next_float(), Vec2(rng.next_float(), rng.next_float()), mode,
                        s))
            value = double(max_component(s.f)) * std::fabs(s.wi.z) / double(s.pdf);
        sum += value;
        sum2 += value * value;
    }
    double mean = sum / n, variance = std::max(0.0, sum2 / n - mean * mean);
    return {mean, std::sqrt(variance / n)};
}

TEST(Bsdf, EveryLobeConservesEnergy) {
    std::vector<NamedLobe> lobes = rough_lobes();
    lobes.push_back({"mirror", Lobe{LobeType::kMirror, Color(1.0f)}});
    Lobe smooth{LobeType::kSmoothDielectric, Color(1.0f)};
    smooth.eta = 1.5f;
    lobes.push_back({"smooth dielectric", smooth});
    for (const NamedLobe& l : lobes)
        for (float cos_o : {1.0f, 0.7f, 0.3f, 0.05f, -0.4f, -0.9f}) {
            SCOPED_TRACE(l.name + ", cos θo = " + std::to_string(cos_o));
            auto [albedo, error] = sampled_albedo(l.lobe, direction_at(cos_o, 0.3f), 20000,
                                                  TransportMode::kImportance);
            EXPECT_LE(albedo, 1.0 + 4.0 * error + 1e-4);
            EXPECT_GT(albedo, 0.0);
        }
}

TEST(Bsdf, WhiteLambertAndMirrorReflectEverything) {
    for (float cos_o : {1.0f, 0.5f, 0.1f}) {
        auto [lambert, error] =
            sampled_albedo(Lobe{LobeType::kLambert, Color(1.0f)}, direction_at(cos_o, 1.0f), 1000,
                           TransportMode::kRadiance);
        EXPECT_NEAR(lambert, 1.0, 1e-5);  // cosine sampling: every sample weighs exactly 1
        auto [mirror, e2] =
            sampled_albedo(Lobe{LobeType::kMirror, Color(1.0f)}, direction_at(cos_o, 1.0f), 100,
                           TransportMode::kRadiance);
        EXPECT_NEAR(mirror, 1.0, 1e-5);
    }
}

// Smooth glass: reflection and refraction share all the energy (importance carries no η²).
TEST(Bsdf, SmoothDielectricSplitsByFresnel) {
    Lobe glass{LobeType::kSmoothDielectric, Color(1.0f)};
    glass.eta = 1.5f;
    Vec3 wo = direction_at(0.6f, 0.0f);
    auto [albedo, error] = sampled_albedo(glass, wo, 20000, TransportMode::kImportance);
    EXPECT_NEAR(albedo, 1.0, 1e-4);
    // Radiance entering the denser medium is compressed by 1/η².
    double r = fresnel_dielectric(0.6f, 1.0f / 1.5f);
    auto [radiance, e2] = sampled_albedo(glass, wo, 20000, TransportMode::kRadiance);
    EXPECT_NEAR(radiance, r + (1.0 - r) / (1.5 * 1.5), 4.0 * e2 + 1e-4);
}

TEST(Bsdf, ReflectionLobesAreReciprocal) {
    Rng rng(1, 2);
    for (const NamedLobe& l : rough_lobes())
        for (int i = 0; i < 200; ++i) {
            SCOPED_TRACE(l.name);
            Vec3 a = direction_at(2.0f * rng.next_float() - 1.0f, 2.0f * kPi * rng.next_float());
            Vec3 b = direction_at(2.0f * rng.next_float() - 1.0f, 2.0f * kPi * rng.next_float());
            // Radiance and importance are adjoint: f_importance(a, b) = f_radiance(b, a); for
            // reflection both equal f(a, b) = f(b, a).
            Color ab = lobe_eval(l.lobe, a, b, TransportMode::kImportance);
            Color ba = lobe_eval(l.lobe, b, a, TransportMode::kRadiance);
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(ab[c], ba[c], 1e-4f * std::max(1.0f, std::fabs(ab[c])));
            if (a.z * b.z > 0.0f) {
                Color aa = lobe_eval(l.lobe, a, b, TransportMode::kRadiance);
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(aa[c], ba[c], 1e-4f * std::max(1.0f, std::fabs(aa[c])));
            }
        }
}

// The chi-square test of Jakob's Mitsuba and pbrt: sample directions, histogram them over
// (cos θ, φ) cells of the whole sphere, and compare with the counts the pdf predicts,
// integrated numerically over each cell; failed samples are a cell of their own.
// `claimed`, when given, is the lobe whose pdf the samples of `lobe` are tested against.
double chi_square_p_value(const Lobe& lobe, Vec3 wo, const Lobe* claimed = nullptr) {
    const Lobe& density = claimed ? *claimed : lobe;
    constexpr int kTheta = 16, kPhi = 32, kSamples = 200000, kSub = 16;
    std::vector<double> observed(kTheta * kPhi + 1, 0.0), expected(kTheta * kPhi + 1, 0.0);
    Rng rng(5, 9);
    for (int i = 0; i < kSamples; ++i) {
        LobeSample s;
        if (!lobe_sample(lobe, wo, rng.next_float(), Vec2(rng.next_float(), rng.next_float()),
                         TransportMode::kRadiance, s)) {
            observed[kTheta * kPhi] += 1.0;
            continue;
        }
        Vec3 w = glm::normalize(s.wi);
        int t = std::clamp(int((w.z + 1.0f) * 0.5f * kTheta), 0, kTheta - 1);
        float phi = std::atan2(w.y, w.x);
        if (phi < 0.0f) phi += 2.0f * kPi;
        int p = std::clamp(int(phi / (2.0f * kPi) * kPhi), 0, kPhi - 1);
        observed[size_t(t * kPhi + p)] += 1.0;
    }
    double total = 0.0;
    for (int t = 0; t < kTheta; ++t)
        for (int p = 0; p < kPhi; ++p) {
            // Midpoint rule on kSub × kSub sub-cells; the cell's solid angle is dz·dφ.
            double sum = 0.0, dz = 2.0 / kTheta / kSub, dphi = 2.0 * kPi / kPhi / kSub;
            for (int i = 0; i < kSub; ++i)
                for (int j = 0; j < kSub; ++j) {
                    double z = -1.0 + (t * kSub + i + 0.5) * dz;
                    double phi = (p * kSub + j + 0.5) * dphi;
                    sum += lobe_pdf(density, wo, direction_at(float(z), float(phi))) * dz * dphi;
                }
            expected[size_t(t * kPhi + p)] = sum * kSamples;
            total += sum;
        }
    expected[kTheta * kPhi] = std::max(0.0, 1.0 - total) * kSamples;
    // Pool cells expected to hold fewer than 5 samples, as the test requires.
    double chi2 = 0.0, pooled_observed = 0.0, pooled_expected = 0.0;
    int dof = -1;
    for (size_t i = 0; i < expected.size(); ++i) {
        if (expected[i] < 5.0) {
            pooled_observed += observed[i];
            pooled_expected += expected[i];
            continue;
        }
        chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
        ++dof;
    }
    if (pooled_expected >= 5.0) {
        chi2 += (pooled_observed - pooled_expected) * (pooled_observed - pooled_expected) /
                pooled_expected;
        ++dof;
    } else if (pooled_observed > 20.0) {
        return 0.0;  // samples where the pdf says there are none
    }
    // Wilson–Hilferty: (χ²/k)^(1/3) is nearly normal with mean 1 − 2/(9k), variance 2/(9k).
    double k = std::max(1, dof), v = 2.0 / (9.0 * k);
    double z = (std::cbrt(chi2 / k) - (1.0 - v)) / std::sqrt(v);
    return 0.5 * std::erfc(z / std::sqrt(2.0));
}

TEST(Bsdf, SamplingMatchesThePdf) {
    for (const NamedLobe& l : rough_lobes())
        for (float cos_o : {0.9f, 0.4f, -0.6f}) {
            SCOPED_TRACE(l.name + ", cos θo = " + std::to_string(cos_o));
            EXPECT_GT(chi_square_p_value(l.lobe, direction_at(cos_o, 0.7f)), 1e-4);
        }
}

// The test can fail: samples of one lobe against the pdf of a slightly wider one are rejected.
TEST(Bsdf, ChiSquareCatchesAPdfThatDisagreesWithTheSampling) {
    Lobe glossy{LobeType::kGgxReflection, Color(1.0f)};
    glossy.alpha = 0.3f;
    Lobe wider = glossy;
    wider.alpha = 0.33f;
    EXPECT_LT(chi_square_p_value(glossy, direction_at(0.8f, 0.0f), &wider), 1e-6);
}

TEST(Bsdf, MaterialsConserveEnergyAndReduceToTheirLobes) {
    Material white;
    white.set_base_color(Color(1.0f));
    Bsdf lambert = make_bsdf(white, SurfaceTexels{}, {Vec3(0, 0, 1), Vec3(0, 0, 1)});
    ASSERT_EQ(lambert.count, 1);
    Vec3 wo = glm::normalize(Vec3(0.3f, 0.1f, 0.9f)), wi = glm::normalize(Vec3(-0.5f, 0.2f, 0.6f));
    EXPECT_NEAR(lambert.eval(wo, wi).x, 1.0f / kPi, 1e-6f);
    EXPECT_NEAR(lambert.pdf(wo, wi), wi.z / kPi, 1e-6f);

    Material plastic = white;
    plastic.specular = Color(0.5f);
    plastic.shininess = 50.0f;
    Material gold;
    gold.metallic_roughness = true;
    gold.base_color = Color(1.0f, 0.78f, 0.34f);
    gold.metallic = 1.0f;
    gold.roughness = 0.4f;
    Material coated = gold;
    coated.metallic = 0.0f;
    coated.base_color = Color(0.9f);
    Material frosted = coated;
    frosted.transmission = 1.0f;
    Material glass = white;
    glass.transmission = 0.9f;
    glass.reflectivity = 0.1f;
    Rng rng(3, 4);
    for (const Material* m : {&plastic, &gold, &coated, &frosted, &glass}) {
        const Vec3 normal = glm::normalize(Vec3(0.2f, 0.3f, 1.0f));
        Bsdf bsdf = make_bsdf(*m, SurfaceTexels{}, {normal, normal});
        for (float cos_o : {0.95f, 0.5f, 0.1f}) {
            Vec3 o = bsdf.frame.to_world(direction_at(cos_o, 2.0f));
            double sum = 0.0;
            const int n = 20000;
            for (int i = 0; i < n; ++i) {
                BsdfSample s;
                if (bsdf.sample(o, rng.next_float(), Vec2(rng.next_float(), rng.next_float()), s,
                                TransportMode::kImportance))
                    sum += max_component(s.f) * std::fabs(glm::dot(s.wi, bsdf.frame.z)) / s.pdf;
            }
            EXPECT_LE(sum / n, 1.02) << cos_o;
        }
    }
}

// glTF's metallicRoughnessTexture scales roughness by its green and metallic by its blue
// channel: a metal whose texture says "no metal, half as rough" is the dielectric of that
// roughness. (Ignored, it left "Box With Spaces" dark metal.)
TEST(MaterialBsdf, TheMetallicRoughnessTextureScalesTheFactors) {
    Material textured;
    textured.metallic_roughness = true;
    textured.base_color = Color(0.6f, 0.5f, 0.4f);
    textured.metallic = 1.0f;
    textured.roughness = 0.8f;
    textured.metallic_roughness_map.texture = 0;
    Texture texture;
    texture.width = texture.height = 1;
    texture.texels = {Vec4(0.3f, 0.5f, 0.0f, 1.0f)};  // R unused (occlusion), G, B
    const std::vector<Texture> textures = {texture};
    const SurfaceTexels texels = surface_texels(
        textured, textures, SurfaceCoordinates{{Vec2(0.5f), Vec2(0.0f)}, Vec4(1.0f)});
    EXPECT_FLOAT_EQ(texels.roughness, 0.5f);
    EXPECT_FLOAT_EQ(texels.metallic, 0.0f);

    Material plain = textured;
    plain.metallic_roughness_map.texture = -1;
    plain.metallic = 0.0f;
    plain.roughness = 0.4f;
    const Vec3 n(0, 0, 1);
    const Bsdf a = make_bsdf(textured, texels, {n, n}),
               b = make_bsdf(plain, SurfaceTexels{}, {n, n});
    Rng rng(3, 4);
    for (int i = 0; i < 64; ++i) {
        const Vec3 wo = glm::normalize(Vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, 1));
        const Vec3 wi = glm::normalize(Vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, 1));
        const Color fa = a.eval(wo, wi), fb = b.eval(wo, wi);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(fa[c], fb[c], 1e-5f * (1.0f + fb[c])) << i;
    }
}

}  // namespace
}  // namespace glint
