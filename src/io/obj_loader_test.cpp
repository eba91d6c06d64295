#include "io/obj_loader.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "io/image_io.h"

#include "support/test_support.h"

namespace glint {
namespace {

Scene load_text(const std::string& obj, Diagnostics* diagnostics_out = nullptr,
                const std::string& dir = ".") {
    Scene scene;
    Diagnostics diagnostics;
    load_obj_from_string(obj, "test.obj", dir, ImportOptions{}, scene, diagnostics);
    if (diagnostics_out) *diagnostics_out = diagnostics;
    return scene;
}

std::string error_of(const std::string& obj) {
    return test::input_error_of([&] { load_text(obj); });
}

TEST(ObjLoader, CornellBoxHasItsObjectsMaterialsAndLight) {
    GLINT_REQUIRE_SHARED();
    Scene scene;
    Diagnostics diagnostics;
    load_obj((test::shared_dir() / "scenes/cornell-box/cornell-box.obj").string(), ImportOptions{},
             scene, diagnostics);
    SceneCounts c = scene.counts();
    EXPECT_EQ(c.objects, 8u);     // floor, ceiling, 3 walls, light, 2 blocks
    EXPECT_EQ(c.triangles, 32u);  // 5 walls + light = 6 quads, blocks 2 × 5 quads
    EXPECT_EQ(c.materials, 4u);
    bool found_light = false;
    for (const Material& m : scene.materials)
        if (m.name == "light") {
            found_light = true;
            EXPECT_EQ(m.emission, Vec3(17, 12, 4));
            EXPECT_EQ(m.ambient, m.base_color);  // no Ka: ambient follows the base colour
        }
    EXPECT_TRUE(found_light);
    for (const Material& m : scene.materials) EXPECT_FALSE(m.unlit) << m.name;  // no illum lines
    Bounds3 b = scene.finite_bounds();
    EXPECT_FLOAT_EQ(b.max.x, 556.0f);
    EXPECT_FLOAT_EQ(b.max.z, 559.2f);
}

TEST(ObjLoader, MapsMtlTermsOntoMaterials) {
    test::TempDir dir;
    dir.file("m.mtl",
             "newmtl glass\nKa 0.1 0.2 0.3\nKd 0.5 0.5 0.5\nKs 0.9 0.9 0.9\nNs 50\nNi 1.33\nd "
             "0.25\nillum 7\n"
             "newmtl plain\nKd 0.2 0.4 0.6\nillum 1\nKs 1 1 1\n");
    Scene scene = load_text(
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl glass\nf 1 2 3\nusemtl plain\nf 1 3 2\n",
        nullptr, dir.path().string());
    ASSERT_EQ(scene.materials.size(), 3u);
    const Material& glass = scene.materials[1];
    EXPECT_EQ(glass.ambient, Vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(glass.diffuse, Vec3(0.5f));
    EXPECT_EQ(glass.specular, Vec3(0.9f));
    EXPECT_FLOAT_EQ(glass.shininess, 50.0f);
    EXPECT_FLOAT_EQ(glass.ior, 1.33f);
    EXPECT_FLOAT_EQ(glass.transmission, 0.75f);
    EXPECT_FLOAT_EQ(glass.reflectivity, 0.9f);
    const Material& plain = scene.materials[2];
    EXPECT_EQ(plain.ambient, Vec3(0.2f, 0.4f, 0.6f));
    EXPECT_EQ(plain.specular, Vec3(0.0f));  // illum 1: no specular
    EXPECT_EQ(scene.meshes[0].face_materials, (std::vector<int32_t>{1, 2}));
}

// Every map tinyobjloader's own test files name is read or warned once by its keyword, with the
// materials that name it; none is dropped silently.
TEST(ObjLoader, MapsGlintDoesNotReadAreWarnedOnceByKeyword) {
    GLINT_REQUIRE_SHARED();
    auto warnings_of = [](const char* file) {
        Scene scene;
        Diagnostics diagnostics;
        load_obj((test::shared_dir() / "assets/obj/tinyobjloader/models" / file).string(),
                 ImportOptions{}, scene, diagnostics);
        return diagnostics.warnings;
    };
    auto count = [](const std::vector<std::string>& warnings, const std::string& part) {
        return std::count_if(warnings.begin(), warnings.end(), [&](const std::string& w) {
            return w.find(part) != std::string::npos;
        });
    };
    const std::vector<std::string> bump = warnings_of("map-bump.obj");
    EXPECT_EQ(count(bump, "material 'Material.001': map_Bump not loaded"), 1);  // no bump.jpg
    const std::vector<std::string> options = warnings_of("texture-options-issue-85.obj");
    EXPECT_EQ(count(options, "map_Ks is not supported, ignored (material 'bm2' and 1 more)"), 1);
    // tinyobjloader reads `-s 0.1 0.2 specular.jpg` as three numbers, leaving no file name.
    EXPECT_EQ(count(options, "'default': map_Ks names no file after its options, ignored"), 1);
    EXPECT_EQ(count(options, "'default': map_Kd names no file after its options, ignored"), 1);
    for (const char* keyword : {"map_Ka ", "map_Ns ", "map_d ", "disp "})
        EXPECT_EQ(count(options, std::string(keyword) + "is not supported"), 1) << keyword;
    EXPECT_EQ(count(options, "map_Kd not loaded"), 2);  // diffuse.jpg is not there
    EXPECT_EQ(count(options, "map_Bump not loaded"), 3);
    const std::vector<std::string> pbr = warnings_of("pbr-mat-ext.obj");
    for (const char* keyword : {"map_Pr ", "map_Pm ", "map_Ps "})
        EXPECT_EQ(count(pbr, std::string(keyword) + "is not supported"), 1) << keyword;
    EXPECT_EQ(count(pbr, "'pbr': map_Ke not loaded"), 1);
    EXPECT_EQ(count(pbr, "'pbr': norm not loaded"), 1);
}

// `norm` is a tangent-space normal map (-bm its scale; the mesh gets tangents from its uvs),
// map_Ke multiplies the emission, and a map's -o and -s move and scale its uvs.
TEST(ObjLoader, NormalAndEmissionMapsAndTheirOptionsAreRead) {
    test::TempDir dir;
    Image texels(2, 2);
    write_image((dir.path() / "t.png").string(), texels, ImageWriteOptions{});
    dir.file("m.mtl",
             "newmtl lamp\nKe 2 2 2\nmap_Ke t.png\nnorm -bm 0.5 t.png\nmap_Kd -o 0.25 0.5 0 -s "
             "2 4 1 t.png\n");
    Scene scene = load_text(
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl lamp\n"
        "f 1/1 2/2 3/3\n",
        nullptr, dir.path().string());
    ASSERT_EQ(scene.materials.size(), 2u);
    const Material& lamp = scene.materials[1];
    EXPECT_TRUE(lamp.emission_map.present());
    EXPECT_TRUE(lamp.normal_map.present());
    EXPECT_FLOAT_EQ(lamp.normal_scale, 0.5f);
    // t.png is decoded once as colour (map_Kd, map_Ke) and once as data (norm).
    EXPECT_EQ(lamp.base_color_map.texture, lamp.emission_map.texture);
    EXPECT_NE(lamp.normal_map.texture, lamp.emission_map.texture);
    EXPECT_EQ(scene.textures.size(), 2u);
    ASSERT_EQ(scene.meshes[0].tangents.size(), 3u);
    EXPECT_NEAR(glm::dot(Vec3(scene.meshes[0].tangents[0]), Vec3(1, 0, 0)), 1.0f, 1e-5f);
    // The file's (u, v) = (0.1, 0.2) is glint's (0.1, 0.8); scaled and offset in the file's
    // coordinates it is (0.45, 1.3), glint's (0.45, −0.3).
    const Vec3 st = lamp.base_color_map.uv_transform * Vec3(0.1f, 0.8f, 1.0f);
    EXPECT_NEAR(st.x, 0.45f, 1e-6f);
    EXPECT_NEAR(st.y, -0.3f, 1e-6f);
}

// `bump` is a height map, shaded as the normal map of its slopes: a ramp rising along u by a
// third a texel, at -bm 1.5, tilts the normal to (−0.5, 0, 1) in the tangent frame — on a quad
// facing +z with u along +x, in the world too — in the ray tracer and the rasterizer alike.
TEST(ObjLoader, BumpMapsShadeAsTheNormalsOfTheirSlopes) {
    test::TempDir dir;
    Image ramp(4, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) ramp.at(x, y) = Color(float(x) / 3.0f);
    ImageWriteOptions linear;
    linear.png_linear = true;
    write_image((dir.path() / "h.png").string(), ramp, linear);
    dir.file("m.mtl", "newmtl bumpy\nKd 1 1 1\nKs 0 0 0\nbump -bm 1.5 h.png\n");
    const std::string obj =
        dir.file("q.obj",
                 "mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\n"
                 "vt 0 1\nvn 0 0 1\nusemtl bumpy\nf 1/1/1 2/2/1 3/3/1 4/4/1\n");
    Scene scene;
    Diagnostics diagnostics;
    load_obj(obj, ImportOptions{}, scene, diagnostics);
    EXPECT_TRUE(diagnostics.warnings.empty());
    const Material& bumpy = scene.materials[1];
    ASSERT_TRUE(bumpy.normal_map.present());
    const Texture& normals = scene.textures[size_t(bumpy.normal_map.texture)];
    const Vec3 tilted = glm::normalize(Vec3(-0.5f, 0.0f, 1.0f));
    for (int x : {1, 2}) {  // inside; the edges wrap onto the ramp's other end
        const Vec3 n = 2.0f * Vec3(normals.texel(x, 1)) - Vec3(1.0f);
        EXPECT_NEAR(n.x, tilted.x, 1e-3f);
        EXPECT_NEAR(n.y, 0.0f, 1e-3f);
        EXPECT_NEAR(n.z, tilted.z, 1e-3f);
    }
    for (const char* method : {"raycast", "raster"}) {
        test::SceneJob job = test::scene_from_json(
            R"({"render": {"width": 3, "height": 3, "integrator": ")" + std::string(method) +
            R"("}, "camera": {"eye": [0, 0, 3], "look_at": [0, 0, 0], "fov": 5},
                "lights": [{"type": "directional", "direction": [0, 0, -1]}],
                "objects": [{"type": "obj", "file": ")" +
            obj + R"("}]})");
        EXPECT_NEAR(test::render(job, 0, nullptr).at(1, 1).x, tilted.z, 1e-3f) << method;
    }
}

// tinyobjloader reports illum 0 (unlit) when the key is missing: the Cornell box's MTL has none
// and rendered flat in the classic integrators. Only a written illum picks the model.
TEST(ObjLoader, AMaterialWithoutIllumIsLitAndIllumZeroIsNot) {
    test::TempDir dir;
    dir.file("m.mtl",
             "newmtl lit\nKd 0.5 0.5 0.5\nKs 0.2 0.2 0.2\nNs 10\n"
             "newmtl unlit\nKd 0.5 0.5 0.5\nillum 0\n");
    Scene scene = load_text(
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl lit\nf 1 2 3\nusemtl unlit\nf 1 3 2\n",
        nullptr, dir.path().string());
    ASSERT_EQ(scene.materials.size(), 3u);
    EXPECT_FALSE(scene.materials[1].unlit);
    EXPECT_EQ(scene.materials[1].specular, Vec3(0.2f));  // as illum 2
    EXPECT_TRUE(scene.materials[2].unlit);
}

TEST(ObjLoader, ConcaveFaceIsTriangulatedByEarClipping) {
    // An L-shaped hexagon: a fan from vertex 1 would cover the notch.
    Scene scene =
        load_text("v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n");
    const TriangleMesh& mesh = scene.meshes[0];
    ASSERT_EQ(mesh.triangle_count(), 4u);
    float area = 0.0f;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        Vec3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
             c = mesh.positions[mesh.indices[3 * t + 2]];
        float signed_area = 0.5f * glm::cross(b - a, c - a).z;
        EXPECT_GT(signed_area, 0.0f);
        area += signed_area;
    }
    EXPECT_NEAR(area, 3.0f, 1e-5f);
}

TEST(ObjLoader, NormalsAndUvsFollowTheFaceCorners) {
    Scene scene = load_text(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1/1 2/2/1 3/3/1\n");
    const TriangleMesh& mesh = scene.meshes[0];
    ASSERT_EQ(mesh.normals.size(), 3u);
    EXPECT_EQ(mesh.normals[0], Vec3(0, 0, 1));
    ASSERT_EQ(mesh.uvs.size(), 3u);
    EXPECT_EQ(mesh.uvs[2], Vec2(0, 0));  // vt 0 1 is the image's top row: v flips to glTF's
    EXPECT_EQ(mesh.uvs[0], Vec2(0, 1));
}

TEST(ObjLoader, IndexOutOfRangeNamesTheLine) {
    EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\n# a comment\nf 1 2 3\nf 1 2 9\n"),
              "test.obj:6: vertex index 9 is out of range (the file has 3)");
    EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//4\n"),
              "test.obj:5: normal index 4 is out of range (the file has 1)");
}

TEST(ObjLoader, NonFiniteNumbersNameTheLine) {
    EXPECT_EQ(error_of("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
              "test.obj:2: 'v' has a number that is not finite");
    EXPECT_NE(
        error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 inf 0\nf 1//1 2//1 3//1\n").find("test.obj:4:"),
        std::string::npos);
}

TEST(ObjLoader, ANonFiniteBumpMultiplierNamesTheMaterial) {
    test::TempDir dir;
    dir.file("m.mtl", "newmtl a\nKd 1 1 1\nbump -bm 1e999 h.png\n");
    EXPECT_EQ(test::input_error_of([&] {
                  load_text("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n", nullptr,
                            dir.path().string());
              }),
              "test.obj:material 'a': -bm is not a finite number");
}

TEST(ObjLoader, MissingMtlWarnsAndUsesTheDefaultMaterial) {
    Diagnostics diagnostics;
    Scene scene = load_text("mtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl x\nf 1 2 3\n",
                            &diagnostics);
    EXPECT_FALSE(diagnostics.warnings.empty());
    EXPECT_EQ(scene.counts().triangles, 1u);
}

TEST(ObjLoader, EmptyFileLoadsNothing) { EXPECT_EQ(load_text("").counts().objects, 0u); }

}  // namespace
}  // namespace glint
