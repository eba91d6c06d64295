// The built-in shaders' batched pixel functions (fragment_batch.h) against their one-fragment
// pixel functions, lane by lane and bit for bit: random fragments, every light type, materials
// with and without specular, ambient and emission, both sides, and every fog model, measure and
// evaluation, height fog included.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/rng.h"
#include "raster/fogged_shader.h"

namespace glint {
namespace {

Scene lit_scene() {
    Scene scene;
    scene.ambient_light = Color(0.05f, 0.06f, 0.07f);
    Light sun;
    sun.type = LightType::kDirectional;
    sun.direction = glm::normalize(Vec3(-0.3f, -1.0f, 0.4f));
    sun.intensity = 0.8f;
    sun.ambient = Color(0.1f, 0.1f, 0.05f);
    Light bulb;
    bulb.position = Vec3(3.0f, 4.0f, -2.0f);
    bulb.attenuation = Vec3(1.0f, 0.1f, 0.02f);
    bulb.range = 40.0f;
    bulb.color = Color(1.0f, 0.8f, 0.6f);
    Light spot;
    spot.type = LightType::kSpot;
    spot.position = Vec3(-5.0f, 6.0f, 1.0f);
    spot.direction = glm::normalize(Vec3(0.2f, -1.0f, -0.1f));
    spot.inner_cone = 0.3f;
    spot.outer_cone = 0.7f;
    scene.lights = {sun, bulb, spot};
    scene.camera = Camera::look_at(Vec3(1.0f, 1.7f, -20.0f), Vec3(3.0f, 1.7f, 0.0f),
                                   Vec3(0.0f, 1.0f, 0.0f), 60.0f);
    Material matte;
    matte.diffuse = Color(0.8f, 0.7f, 0.6f);
    Material shiny = matte;
    shiny.specular = Color(0.5f);
    shiny.shininess = 40.0f;
    shiny.ambient = Color(0.3f, 0.2f, 0.1f);
    shiny.emission = Color(0.02f, 0.0f, 0.01f);
    shiny.base_color = Color(0.9f, 0.5f, 0.2f);
    scene.materials = {matte, shiny};
    return scene;
}

// Random fragments (some normals of zero length) as a batch, and each lane as a Varyings.
FragmentBatch random_batch(Rng& rng, int varyings, bool front, std::vector<Varyings>& lanes) {
    FragmentBatch batch;
    batch.count = kBatch;
    batch.front_facing = front;
    lanes.assign(kBatch, Varyings{});
    for (int i = 0; i < kBatch; ++i)
        for (int k = 0; k < varyings; ++k) {
            float v = rng.next_float() * 100.0f - 50.0f;
            if (k >= 3 && k < 6) v = i == 3 ? 0.0f : rng.next_float() * 2.0f - 1.0f;  // normal
            if (k >= 6) v = rng.next_float() * 1.4f - 0.2f;  // colours, fog factors, uv
            batch.v[k][i] = lanes[size_t(i)].v[k] = v;
        }
    return batch;
}

template <typename S>
void expect_batch_matches_pixels(const S& shader, const std::string& what) {
    ASSERT_TRUE(shades_batches(shader)) << what;
    Rng rng(11, 5);
    for (int round = 0; round < 40; ++round) {
        std::vector<Varyings> lanes;
        FragmentBatch batch = random_batch(rng, S::kVaryings, round % 2 == 0, lanes);
        // What batch_varyings() leaves out is not interpolated: it must not be read.
        for (int k = 0; k < S::kVaryings; ++k)
            if (!(shader.batch_varyings() >> k & 1u))
                for (float& v : batch.v[k]) v = std::numeric_limits<float>::quiet_NaN();
        ColorBatch colors;
        shader.pixels(batch, colors);
        static constexpr Varyings kNone{};
        for (int i = 0; i < kBatch; ++i) {
            const Vec4 one =
                Vec4(shader.pixel(Fragment{lanes[size_t(i)], kNone, kNone, batch.front_facing}));
            const float lane[3] = {colors.r[i], colors.g[i], colors.b[i]};
            for (int k = 0; k < 3; ++k)
                ASSERT_EQ(0, std::memcmp(&lane[k], &one[k], sizeof(float)))
                    << what << ", round " << round << ", lane " << i << ", channel " << k << ": "
                    << lane[k] << " batched, " << one[k] << " alone";
        }
    }
}

template <typename S>
void expect_all_fogs(Scene& scene, const ShaderUniforms& u, const std::string& name) {
    expect_batch_matches_pixels(S{u}, name);
    const FogMode modes[] = {FogMode::kLinear, FogMode::kExp, FogMode::kExp2};
    const FogDistance distances[] = {FogDistance::kRange, FogDistance::kViewDepth,
                                     FogDistance::kPlane, FogDistance::kDeviceDepth};
    const FogEvaluation evaluations[] = {FogEvaluation::kPixel, FogEvaluation::kCoordinate,
                                         FogEvaluation::kVertex};
    for (FogMode mode : modes)
        for (FogDistance distance : distances)
            for (FogEvaluation evaluation : evaluations)
                for (bool height : {false, true}) {
                    FogSettings& fog = scene.fog;
                    fog = FogSettings{};
                    fog.mode = mode;
                    fog.distance = distance;
                    fog.evaluation = evaluation;
                    fog.start = 5.0f;
                    fog.end =
                        mode == FogMode::kLinear && height ? 5.0f : 60.0f;  // also start == end
                    fog.density = 0.04f;
                    fog.color = Color(0.55f, 0.6f, 0.7f);
                    fog.height.enabled = height;
                    const SceneFog scene_fog(scene, 16.0f / 9.0f);
                    expect_batch_matches_pixels(FoggedShader<S>{S{u}, &scene_fog},
                                                name + " fog " + std::to_string(int(mode)) + "/" +
                                                    std::to_string(int(distance)) + "/" +
                                                    std::to_string(int(evaluation)) +
                                                    (height ? " height" : ""));
                }
    scene.fog = FogSettings{};
}

TEST(FragmentBatch, BuiltInShadersGiveTheBitsOfTheirPixelFunction) {
    Scene scene = lit_scene();
    const std::vector<MipTexture> no_mips;
    for (size_t m = 0; m < scene.materials.size(); ++m)
        for (bool infinite_viewer : {false, true}) {
            ShaderUniforms u{Mat4(1.0f),
                             scene.camera.eye(),
                             &scene.materials[m],
                             &scene,
                             &no_mips,
                             infinite_viewer ? Vec3(0.0f, 0.0f, 1.0f) : Vec3(0.0f),
                             nullptr,
                             true};
            u.plain = true;
            const std::string name = "material " + std::to_string(m) +
                                     (infinite_viewer ? ", infinite viewer" : ", local viewer");
            expect_all_fogs<PhongShader>(scene, u, "phong, " + name);
            expect_all_fogs<UnlitShader>(scene, u, "unlit, " + name);
            expect_all_fogs<GouraudShader>(scene, u, "gouraud, " + name);
        }
}

TEST(FragmentBatch, ShadersOfTexturedOrNonClassicMaterialsShadeOneFragmentAtATime) {
    Scene scene = lit_scene();
    const std::vector<MipTexture> no_mips;
    ShaderUniforms u{Mat4(1.0f), Vec3(0.0f), &scene.materials[0], &scene, &no_mips, Vec3(0.0f),
                     nullptr,    false};
    EXPECT_FALSE(shades_batches(PhongShader{u}));
    EXPECT_FALSE(shades_batches(UnlitShader{u}));
    EXPECT_FALSE(shades_batches(GouraudShader{u}));
    EXPECT_FALSE(shades_batches(NormalsShader{u}));  // has no batched form
}

}  // namespace
}  // namespace glint
