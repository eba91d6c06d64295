#include <gtest/gtest.h>

#include "film/tone_map.h"
#include "render/renderer.h"
#include "support/test_support.h"
#include "trace/camera_rays.h"

// The rasterizer's fog against the GL equations, against itself per vertex and per pixel, and
// against the ray tracer's.

namespace glint {
namespace {

// A lit ground quad seen at an angle, under one attenuated point light with GL-style material
// terms; each test gives the fog. The quad runs from z = −50 to `near_z` (the eye is at z = 6).
test::SceneJob grid_scene(const std::string& fog_json, int near_z = 10) {
    std::string json = R"({
        "render": {"width": 96, "height": 64, "integrator": "raster", "shading": "phong"},
        "camera": {"eye": [0, 2, 6], "look_at": [0, 0, -4], "fov": 50, "near": 0.1, "far": 100},
        "ambient": [0.1, 0.1, 0.1],
        "materials": {"ground": {"base_color": [0.8, 0.7, 0.6], "ambient": [0.5, 0.5, 0.5],
                                 "specular": [0.3, 0.3, 0.3], "shininess": 16}},
        "lights": [{"type": "point", "position": [1, 3, 0], "intensity": 1.5, "attenuation": [1, 0.1, 0.02],
                    "ambient": [0.05, 0.05, 0.05]}],
        "fog": )" + fog_json +
                       R"(,
        "objects": [{"type": "polygon", "material": "ground",
                     "vertices": [[-30, 0, )" +
                       std::to_string(near_z) + R"(], [30, 0, )" + std::to_string(near_z) +
                       R"(], [30, 0, -50], [-30, 0, -50]]}]})";
    return test::scene_from_json(json);
}

// The GL fixed-function colour of the ground at p, seen from eye, in double precision, fogged.
glm::dvec3 gl_reference(Vec3 p_float, const FogSettings& fog) {
    glm::dvec3 p(p_float), eye(0, 2, 6), light(1, 3, 0), n(0, 1, 0);
    glm::dvec3 diffuse(0.8, 0.7, 0.6), ambient(0.5), specular(0.3);
    double d = glm::length(light - p);
    glm::dvec3 l = (light - p) / d, v = glm::normalize(eye - p);
    double att = 1.0 / (1.0 + 0.1 * d + 0.02 * d * d);
    double n_dot_l = std::max(0.0, glm::dot(n, l));
    glm::dvec3 c = ambient * 0.1 + att * (ambient * 0.05 + diffuse * (1.5 * n_dot_l));
    if (n_dot_l > 0.0)
        c += att * specular * 1.5 * std::pow(std::max(0.0, glm::normalize(l + v).y), 16.0);
    double f = test::gl_fog_factor(fog, glm::length(p - eye));
    return f * c + (1.0 - f) * glm::dvec3(fog.color);
}

TEST(RasterFog, MatchesTheGlEquationsInEightBits) {
    for (const char* fog_json :
         {R"({"mode": "linear", "start": 2, "end": 40, "color": [0.6, 0.65, 0.7]})",
          R"({"mode": "exp", "density": 0.08, "color": [0.6, 0.65, 0.7]})",
          R"({"mode": "exp2", "density": 0.06, "color": [0.6, 0.65, 0.7]})"}) {
        SCOPED_TRACE(fog_json);
        test::SceneJob scene = grid_scene(fog_json);
        Image image = render(scene, 0, nullptr);
        std::vector<uint8_t> bytes = to_linear_rgb8(image);
        CameraRays rays(scene.camera, 96, 64);
        size_t pixels = 0, within_one_level = 0, identical = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 96; ++x) {
                Ray r = rays.generate(Vec2(x + 0.5f, y + 0.5f));
                if (r.direction.y >= 0.0f) continue;
                Vec3 p = r.at(-r.origin.y / r.direction.y);
                if (p.z < -49.0f || std::fabs(p.x) > 29.0f) continue;
                glm::dvec3 expected = glm::clamp(gl_reference(p, scene.fog), 0.0, 1.0);
                bool ok = true, same = true;
                for (int c = 0; c < 3; ++c) {
                    int want = int(std::floor(expected[c] * 255.0 + 0.5));
                    const int off =
                        std::abs(int(bytes[3 * (size_t(y) * 96 + size_t(x)) + size_t(c)]) - want);
                    ok = ok && off <= 1;
                    same = same && off == 0;
                }
                ++pixels;
                within_one_level += ok;
                identical += same;
            }
        EXPECT_GT(pixels, 2000u);
        EXPECT_EQ(within_one_level, pixels);
        EXPECT_GE(double(identical), 0.999 * double(pixels));
    }
}

double mean_difference(const Image& a, const Image& b) {
    double sum = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
        sum += glm::length(glm::dvec3(a.pixels[i] - b.pixels[i]));
    return sum / double(a.pixels.size());
}

TEST(RasterFog, VertexFogWithTessellationConvergesToPixelFog) {
    // Exp² fog over a ground quad of two huge triangles: per-vertex fog is far off, and each level
    // of tessellation brings it closer to the per-pixel result.
    test::SceneJob scene = grid_scene(R"({"mode": "exp2", "density": 0.05, "color": [1, 1, 1]})");
    Image pixel = render(scene, 0, nullptr);
    double previous = 1e9;
    for (int level : {0, 2, 4}) {
        scene.fog.evaluation = FogEvaluation::kVertex;
        scene.fog.vertex_tessellation = level;
        double difference = mean_difference(render(scene, 0, nullptr), pixel);
        EXPECT_LT(difference, previous) << level;
        previous = difference;
    }
    EXPECT_LT(previous, 0.01);
}

double max_difference(const Image& a, const Image& b) {
    double most = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
        most = std::max(most, double(max_component(glm::abs(a.pixels[i] - b.pixels[i]))));
    return most;
}

// Linear fog of the depth buffer's z (Direct3D's Z fog) is affine in screen space, as the depth
// is, and linear fog of the view depth (W fog) is affine in world space: evaluated per vertex
// and interpolated each its way, both are the per-pixel fog exactly, whether the quad lies
// wholly in front of the camera or reaches behind the eye (where a vertex's own depth means
// nothing and only its homogeneous form interpolates right, and its factor is far outside
// [0, 1]).
TEST(RasterFog, LinearZAndWFogPerVertexIsPixelFog) {
    for (
        const char* fog_json :
        {R"({"mode": "linear", "distance": "depth", "start": 0.9, "end": 1.0, "color": [1, 1, 1]})",
         R"({"mode": "linear", "distance": "view", "start": 3, "end": 40, "color": [1, 1, 1]})"})
        for (int near_z : {-2, 10}) {
            SCOPED_TRACE(std::string(fog_json) +
                         ", the quad's near side at z = " + std::to_string(near_z));
            test::SceneJob scene = grid_scene(fog_json, near_z);
            const Image pixel = render(scene, 0, nullptr);
            for (FogEvaluation evaluation : {FogEvaluation::kVertex, FogEvaluation::kCoordinate}) {
                scene.fog.evaluation = evaluation;
                EXPECT_LT(max_difference(render(scene, 0, nullptr), pixel), 1e-5)
                    << name_of(kFogEvaluationNames, evaluation);
            }
        }
}

// A 3 km ground quad of two triangles under exp² fog: the uniform split at its maximum (4⁶
// triangles each) still leaves the per-vertex fog far off near the eye; the split by distance
// brings it within a level or two everywhere, and leaves no crack (a red background would show
// through one).
TEST(RasterFog, VertexFogSplitByDistanceIsWithinItsToleranceOnAHugeQuad) {
    const std::string json = R"({
        "render": {"width": 160, "height": 90, "integrator": "raster", "shading": "unlit",
                   "background": [1, 0, 0]},
        "camera": {"eye": [0, 1.7, 0], "look_at": [0, 0.5, -20], "fov": 70, "near": 0.1,
                   "far": 5000},
        "materials": {"ground": {"base_color": [0.3, 0.5, 0.2]}},
        "fog": {"mode": "exp2", "density": 0.01, "color": [0.7, 0.75, 0.8]},
        "objects": [{"type": "polygon", "material": "ground",
                     "vertices": [[-1500, 0, 1500], [1500, 0, 1500], [1500, 0, -1500],
                                  [-1500, 0, -1500]]}]})";
    test::SceneJob scene = test::scene_from_json(json);
    const Image pixel = render(scene, 0, nullptr);
    scene.fog.evaluation = FogEvaluation::kVertex;
    scene.fog.vertex_tessellation = 6;
    const double uniform = max_difference(render(scene, 0, nullptr), pixel);
    EXPECT_GT(uniform, 0.05);
    scene.fog.vertex_tessellation = 0;
    scene.fog.vertex_tolerance = 1.0f / 255.0f;
    const Image split = render(scene, 0, nullptr);
    EXPECT_LT(max_difference(split, pixel), 2.0 / 255.0) << "the uniform split: " << uniform;
    for (size_t i = 0; i < pixel.pixels.size(); ++i)
        ASSERT_EQ(split.pixels[i] == Color(1, 0, 0), pixel.pixels[i] == Color(1, 0, 0))
            << "pixel " << i % 160 << ", " << i / 160;
}

TEST(RasterFog, RasterAndRaycastImagesOfAFoggedSceneAgree) {
    test::SceneJob scene =
        grid_scene(R"({"mode": "exp", "density": 0.05, "color": [0.5, 0.6, 0.7], "background": true,
        "height": {"density": 0.1, "falloff": 0.8, "height": 0.5, "inscattering": [0.7, 0.7, 0.8]}})");
    scene.background = Color(0.1f, 0.2f, 0.4f);
    Image drawn = render(scene, 0, nullptr);
    scene.settings.method = Method::kRaycast;
    scene.settings.filter = PixelFilter::kPoint;  // the rasterizer's pixel centres
    Image traced = render(scene, 0, nullptr);
    size_t agree = 0;
    for (size_t i = 0; i < drawn.pixels.size(); ++i) {
        bool same = true;
        for (int c = 0; c < 3; ++c)
            same = same && std::fabs(drawn.pixels[i][c] - traced.pixels[i][c]) <= 1.0f / 255.0f;
        agree += same;
    }
    EXPECT_GE(double(agree), 0.995 * double(drawn.pixels.size()));
}

// A blended surface in front of a fogged background is blended over the fogged background,
// with its own fog: the background was once painted after blended surfaces, over them, which
// took the glass for background and fogged it away.
TEST(RasterFog, BlendedSurfacesShowOverAFoggedBackground) {
    for (const RasterPipeline pipeline : {RasterPipeline::kForward, RasterPipeline::kDeferred}) {
        test::SceneJob scene = test::scene_from_json(R"({
            "render": {"width": 9, "height": 9, "integrator": "raster"},
            "camera": {"eye": [0, 0, 0], "look_at": [0, 0, -1], "fov": 40},
            "fog": {"mode": "exp", "density": 0.1, "color": [1, 1, 1], "background": true},
            "materials": {"glass": {"base_color": [1, 0, 0], "unlit": true}},
            "objects": [{"type": "polygon", "material": "glass",
                         "vertices": [[-1, -1, -2], [1, -1, -2], [1, 1, -2], [-1, 1, -2]]}]})");
        for (Material& m : scene.materials)
            if (m.name == "glass") {
                m.alpha_mode = AlphaMode::kBlend;
                m.alpha = 0.5f;
            }
        scene.settings.pipeline = pipeline;
        const Color c = test::render(scene, 0, nullptr).at(4, 4);
        // The glass at distance 2, fogged by e^−0.2, blended half over the white of the fog.
        const float f = std::exp(-0.2f);
        const Color glass = f * Color(1, 0, 0) + (1.0f - f) * Color(1.0f);
        const Color expected = 0.5f * glass + 0.5f * Color(1.0f);
        EXPECT_NEAR(c.x, expected.x, 1e-4f);
        EXPECT_NEAR(c.y, expected.y, 1e-4f);
        EXPECT_NEAR(c.z, expected.z, 1e-4f);
    }
}

}  // namespace
}  // namespace glint
