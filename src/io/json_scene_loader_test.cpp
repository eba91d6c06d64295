#include "io/json_scene_loader.h"

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace glint {
namespace {

using test::input_error_of;
using test::scene_from_json;

TEST(JsonScene, ReadsEveryPartOfTheFormat) {
    test::SceneJob scene = scene_from_json(R"({
        "render": {"width": 320, "height": 200, "spp": 8, "integrator": "depth", "max_depth": 3,
                   "seed": 17, "background": [0.1, 0.2, 0.3]},
        "camera": {"eye": [0, 1, 5], "look_at": [0, 1, 0], "up": [0, 1, 0], "fov": 50,
                   "near": 0.5, "far": 500},
        "ambient": [0.05, 0.05, 0.05],
        "materials": {
            "red": {"base_color": [0.8, 0.1, 0.1], "specular": [1, 1, 1], "shininess": 32},
            "classic": {"base_color": [0.5, 0.5, 0.5], "ambient": [0.1, 0.2, 0.3]}
        },
        "lights": [
            {"type": "point", "position": [0, 4, 0], "intensity": 10, "attenuation": [1, 0, 0]},
            {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "inner_angle": 10, "outer_angle": 20},
            {"type": "directional", "direction": [0, -1, -1]}
        ],
        "objects": [
            {"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "red"},
            {"type": "plane", "point": [0, 0, 0], "normal": [0, 2, 0]},
            {"type": "box", "min": [-1, 0, -1], "max": [1, 1, 1], "material": {"base_color": [0, 1, 0]}},
            {"type": "polygon", "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], "material": "classic"}
        ]
    })");
    EXPECT_EQ(scene.settings.width, 320);
    EXPECT_EQ(scene.settings.samples_per_pixel, 8);
    EXPECT_EQ(scene.settings.method, Method::kDepth);
    EXPECT_EQ(scene.settings.seed, 17u);
    EXPECT_FLOAT_EQ(scene.background.z, 0.3f);
    EXPECT_TRUE(scene.has_camera);
    EXPECT_FLOAT_EQ(scene.camera.near_clip, 0.5f);
    EXPECT_EQ(scene.camera.eye(), Vec3(0, 1, 5));
    SceneCounts c = scene.counts();
    EXPECT_EQ(c.objects, 4u);
    EXPECT_EQ(c.spheres + c.planes + c.boxes + c.polygons, 4u);
    EXPECT_EQ(c.lights, 3u);
    EXPECT_EQ(c.materials, 3u);                        // two named, one inline
    EXPECT_EQ(scene.planes[0].normal, Vec3(0, 1, 0));  // normalised
    const Material& red = scene.materials[size_t(scene.instances[0].material)];
    EXPECT_EQ(red.ambient, red.base_color);  // ambient and diffuse default to the base colour
    EXPECT_EQ(red.diffuse, red.base_color);
    const Material& classic = scene.materials[size_t(scene.instances[3].material)];
    EXPECT_EQ(classic.ambient, Vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(scene.lights[0].attenuation, Vec3(1, 0, 0));
    EXPECT_NEAR(scene.lights[1].outer_cone, glm::radians(20.0f), 1e-6f);
    EXPECT_NEAR(glm::length(scene.lights[2].direction), 1.0f, 1e-6f);
}

TEST(JsonScene, ErrorsNameTheJsonPointer) {
    auto error = [](const char* json) { return input_error_of([&] { scene_from_json(json); }); };
    EXPECT_EQ(error(R"({"objects": [{"type": "sphere", "radius": -1}]})"),
              "test.json:/objects/0/radius: must be positive");
    EXPECT_NE(
        error(R"({"objects": [{"type": "sphere", "radius": "big"}]})").find("/objects/0/radius"),
        std::string::npos);
    EXPECT_NE(
        error(R"({"objects": [{"type": "sphere", "radus": 1}]})").find("unknown member 'radus'"),
        std::string::npos);
    EXPECT_NE(error(R"({"objects": [{"type": "teapot"}]})").find("/objects/0/type"),
              std::string::npos);
    EXPECT_NE(error(R"({"render": {"width": 0}})").find("/render/width"), std::string::npos);
    EXPECT_NE(error(R"({"render": {"width": 1.5}})").find("integer"), std::string::npos);
    EXPECT_NE(error(R"({"objects": [{"type": "sphere", "radius": 1e999}]})").find("finite"),
              std::string::npos);
    EXPECT_NE(
        error(R"({"objects": [{"type": "sphere", "material": "nope"}]})").find("no material named"),
        std::string::npos);
    EXPECT_NE(error(R"({"objects": [{"type": "box", "min": [0, 0, 0], "max": [1, 0, 1]}]})")
                  .find("min < max"),
              std::string::npos);
    EXPECT_NE(error(R"({"objects": [{"type": "polygon", "vertices": [[0,0,0],[1,0,0]]}]})")
                  .find("at least 3"),
              std::string::npos);
    EXPECT_NE(
        error(
            R"({"objects": [{"type": "polygon", "vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,5]]}]})")
            .find("one plane"),
        std::string::npos);
    EXPECT_NE(error(R"({"camera": {"eye": [0, 0, 0], "look_at": [0, 0, 0]}})").find("/camera"),
              std::string::npos);
    EXPECT_NE(error("[1, 2]").find("JSON object"), std::string::npos);
}

TEST(JsonScene, SyntaxErrorsNameLineAndColumn) {
    std::string error =
        input_error_of([] { scene_from_json("{\n  \"render\": {\"width\": 10,,}\n}"); });
    EXPECT_EQ(error.rfind("test.json:2:", 0), 0u) << error;
    EXPECT_NE(error.find("invalid JSON"), std::string::npos);
}

TEST(JsonScene, RelativeMeshPathsResolveAgainstTheSceneFile) {
    test::TempDir dir;
    std::filesystem::create_directories(dir.path() / "meshes");
    dir.file("meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    std::string scene_path =
        dir.file("scene.json", R"({"objects": [{"type": "obj", "file": "meshes/tri.obj",
        "transform": {"translate": [0, 0, -3]}, "material": {"base_color": [1, 0, 0]}}]})");
    Scene scene;
    Diagnostics diagnostics;
    load_json_scene(scene_path, scene, diagnostics);
    ASSERT_EQ(scene.instances.size(), 1u);
    EXPECT_EQ(scene.counts().triangles, 1u);
    EXPECT_TRUE(scene.instances[0].override_face_materials);
    EXPECT_EQ(scene.materials[size_t(scene.instances[0].material)].base_color, Vec3(1, 0, 0));
    EXPECT_EQ(scene.instances[0].world_from_object.point(Vec3(0)), Vec3(0, 0, -3));
}

TEST(JsonScene, MissingMeshFileIsAnErrorNamingIt) {
    std::string error = input_error_of(
        [] { scene_from_json(R"({"objects": [{"type": "obj", "file": "nope.obj"}]})"); });
    EXPECT_NE(error.find("nope.obj"), std::string::npos);
    EXPECT_NE(error.find("no such file"), std::string::npos);
}

TEST(JsonScene, MissingTextureWarnsAndKeepsTheBaseColour) {
    Scene scene;
    Diagnostics diagnostics;
    load_json_scene_from_string(R"({"materials": {"m": {"base_color_texture": "missing.png"}}})",
                                "test.json", ".", scene, diagnostics);
    ASSERT_EQ(diagnostics.warnings.size(), 1u);
    EXPECT_NE(diagnostics.warnings[0].find("/materials/m/base_color_texture"), std::string::npos);
    EXPECT_EQ(scene.materials.back().base_color_map.texture, -1);
}

}  // namespace
}  // namespace glint
