#include "io/pbrt_loader.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "io/scene_loader.h"
#include "support/test_support.h"

// pbrt-v4 scenes: the Bitterli scenes load with their camera, film and materials; transforms and
// parameters read as pbrt defines them; malformed files are errors with the line.

namespace glint {
namespace {

std::string bitterli(const std::string& relative) {
    return (test::assets_dir() / "scenes-pbrt-mitsuba/bitterli-pbrt-v4" / relative).string();
}

const Material* material_named(const Scene& scene, const std::string& name) {
    for (const Material& m : scene.materials)
        if (m.name == name) return &m;
    return nullptr;
}

TEST(Pbrt, TheThreeBitterliScenesLoad) {
    GLINT_REQUIRE_SHARED();
    for (const char* file : {"cornell-box/scene-v4.pbrt", "veach-bidir/pbrt/scene-v4.pbrt",
                             "veach-mis/pbrt/scene-v4.pbrt"}) {
        SCOPED_TRACE(file);
        Diagnostics diagnostics;
        RenderSection render;
        Scene scene = load_scene(bitterli(file), diagnostics, &render);
        EXPECT_TRUE(scene.has_camera);
        EXPECT_GT(scene.counts().triangles, 10u);
        EXPECT_GT(scene.counts().emissive_materials, 0u);
        EXPECT_EQ(render.value["integrator"], "path");
        EXPECT_GT(render.value["spp"].get<int>(), 0);
    }
}

TEST(Pbrt, TheCornellBoxCameraAndMaterialsAreRead) {
    GLINT_REQUIRE_SHARED();
    Diagnostics diagnostics;
    RenderSection render;
    Scene scene = load_scene(bitterli("cornell-box/scene-v4.pbrt"), diagnostics, &render);
    EXPECT_EQ(render.value["width"], 1024);
    EXPECT_EQ(render.value["height"], 1024);
    EXPECT_EQ(render.value["spp"], 64);
    EXPECT_EQ(render.value["max_depth"], 65);
    // Transform [1 0 0 0  0 1 0 0  0 0 -1 0  0 -1 6.8 1] is camera-from-world: the eye at
    // (0, 1, 6.8), looking down −z with +y up and +x to the right.
    const Mat4& m = scene.camera.world_from_view;
    EXPECT_NEAR(glm::distance(Vec3(m[3]), Vec3(0, 1, 6.8f)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::distance(-Vec3(m[2]), Vec3(0, 0, -1)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::distance(Vec3(m[0]), Vec3(1, 0, 0)), 0.0f, 1e-5f);
    EXPECT_FLOAT_EQ(scene.camera.vertical_fov_degrees, 19.5f);
    const Material* left = material_named(scene, "LeftWall");
    ASSERT_NE(left, nullptr);
    EXPECT_EQ(left->diffuse, Color(0.63f, 0.065f, 0.05f));
}

TEST(Pbrt, ConductorsTakeF0FromTheirComplexIndexAndRoughnessAsPbrtDoes) {
    GLINT_REQUIRE_SHARED();
    Diagnostics diagnostics;
    Scene scene = load_scene(bitterli("veach-mis/pbrt/scene-v4.pbrt"), diagnostics);
    const Material* smooth = material_named(scene, "Smooth");
    ASSERT_NE(smooth, nullptr);
    EXPECT_TRUE(smooth->metallic_roughness);
    EXPECT_FLOAT_EQ(smooth->metallic, 1.0f);
    // remaproughness false: pbrt's α is the parameter, 0.01; glint's α = roughness².
    EXPECT_NEAR(smooth->roughness * smooth->roughness, 0.01f, 1e-6f);
    // Copper's F0 = ((η − 1)² + k²) / ((η + 1)² + k²) per channel.
    const double eta = 0.200438, k = 3.912949;
    EXPECT_NEAR(smooth->base_color.x,
                ((eta - 1) * (eta - 1) + k * k) / ((eta + 1) * (eta + 1) + k * k), 1e-5);
}

TEST(Pbrt, TransformsCompose) {
    test::TempDir dir;
    std::string path = dir.file("t.pbrt", R"(
        LookAt 0 0 5  0 0 0  0 1 0
        Camera "perspective" "float fov" [ 30 ]
        Film "rgb" "integer xresolution" [ 200 ] "integer yresolution" [ 100 ]
        WorldBegin
        AttributeBegin
          Translate 1 2 3
          Scale 2 2 2
          Shape "trianglemesh" "point3 P" [ 0 0 0  1 0 0  0 1 0 ] "integer indices" [ 0 1 2 ]
        AttributeEnd
        Shape "sphere" "float radius" 0.5
        LightSource "point" "rgb I" [ 3.14159265 3.14159265 3.14159265 ] "point3 from" [ 0 4 0 ]
    )");
    Diagnostics diagnostics;
    Scene scene = load_scene(path, diagnostics);
    ASSERT_EQ(scene.instances.size(), 2u);
    EXPECT_EQ(scene.instances[0].world_from_object.point(Vec3(1, 0, 0)), Vec3(3, 2, 3));
    EXPECT_EQ(scene.instances[1].world_from_object.point(Vec3(0, 0, 0)), Vec3(0, 0, 0));
    EXPECT_NEAR(glm::distance(Vec3(scene.camera.world_from_view[3]), Vec3(0, 0, 5)), 0.0f, 1e-6f);
    EXPECT_FLOAT_EQ(scene.camera.vertical_fov_degrees, 30.0f);  // the shorter side is vertical
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_NEAR(scene.lights[0].color.x * scene.lights[0].intensity, 1.0f, 1e-6f);  // I / π
    EXPECT_EQ(scene.lights[0].position, Vec3(0, 4, 0));
}

TEST(Pbrt, MalformedFilesAreErrorsWithTheLineAndTheRestIsWarnedByName) {
    test::TempDir dir;
    auto expect_error = [&](const std::string& text, const std::string& words) {
        std::string path = dir.file("bad.pbrt", text);
        Diagnostics diagnostics;
        RenderSection render;  // the render settings a file sets are read too
        try {
            load_scene(path, diagnostics, &render);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    expect_error(
        "WorldBegin\nShape \"trianglemesh\" \"point3 P\" [ 0 0 0 1 0 0 0 1 0 ] "
        "\"integer indices\" [ 0 1 5 ]",
        "bad.pbrt:2: index 5");
    expect_error("Translate 1 2", "Translate expects 3 numbers");
    expect_error("WorldBegin\nShape \"trianglemesh\" \"point3 P\" [ 0 0 0 ",
                 "bad.pbrt:2: unclosed");
    expect_error("Film \"rgb\" \"string filename\" \"unterminated", "unterminated string");
    expect_error("AttributeEnd", "without a matching begin");
    expect_error("WorldBegin\nScale 0 0 0\nShape \"sphere\"",
                 "bad.pbrt:3: the shape's transform is singular");
    expect_error("NamedMaterial \"nowhere\"", "no material named");
    expect_error("Include \"bad.pbrt\"", "Include nests deeper");
    // Found by the fuzzer: converted to int before the range check, undefined behaviour.
    expect_error("Sampler \"halton\" \"integer pixelsamples\" 4.4e95",
                 "bad.pbrt:1: \"pixelsamples\" must be a whole number from 1 to 1048576");
    expect_error("Film \"rgb\" \"integer xresolution\" 1e95", "\"xresolution\" must be");
    expect_error("Integrator \"path\" \"integer maxdepth\" -1e40", "\"maxdepth\" must be");

    std::string path = dir.file("warn.pbrt",
                                "WorldBegin\nMakeNamedMedium \"fog\" \"string type\" "
                                "\"homogeneous\"\nShape \"disk\" \"float radius\" 1\n"
                                "Shape \"disk\" \"float radius\" 2\n");
    Diagnostics diagnostics;
    load_scene(path, diagnostics);
    size_t disks = 0, media = 0;
    for (const std::string& w : diagnostics.warnings) {
        disks += w.find("Shape \"disk\" is not supported") != std::string::npos;
        media += w.find("MakeNamedMedium is not supported") != std::string::npos;
    }
    EXPECT_EQ(disks, 1u);
    EXPECT_EQ(media, 1u);
}

}  // namespace
}  // namespace glint
