#include "io/gltf_loader.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <tuple>

#include "core/error.h"
#include "support/cli_run.h"
#include "support/test_support.h"

namespace glint {
namespace {

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t v = uint32_t(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= uint32_t(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) v |= bytes[i + 2];
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[v & 63] : '=';
    }
    return out;
}

// A quad as four positions (float VEC3) and six u16 indices, in one embedded buffer.
struct QuadDocument {
    nlohmann::json json;

    QuadDocument() {
        std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
        std::vector<uint16_t> indices = {0, 1, 2, 0, 2, 3};
        std::vector<uint8_t> bytes(48 + 12);
        std::memcpy(bytes.data(), positions.data(), 48);
        std::memcpy(bytes.data() + 48, indices.data(), 12);
        json = nlohmann::json::parse(R"({
            "asset": {"version": "2.0"},
            "scene": 0,
            "scenes": [{"nodes": [0]}],
            "nodes": [{"mesh": 0, "translation": [0, 0, -2], "children": [1]},
                      {"mesh": 0, "scale": [2, 2, 2]}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
            "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 1],
                           "metallicFactor": 0.3, "roughnessFactor": 0.6}, "doubleSided": true,
                           "emissiveFactor": [1, 1, 1],
                           "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}}],
            "accessors": [
                {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}
            ],
            "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                            {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
            "buffers": [{"byteLength": 60}]
        })");
        json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bytes);
    }

    Scene load(Diagnostics* diagnostics_out = nullptr) const {
        std::string text = json.dump();
        Scene scene;
        Diagnostics diagnostics;
        load_gltf_from_memory(reinterpret_cast<const uint8_t*>(text.data()), text.size(),
                              "test.gltf", ".", ImportOptions{}, scene, diagnostics);
        if (diagnostics_out) *diagnostics_out = diagnostics;
        return scene;
    }

    std::string error() const {
        return test::input_error_of([&] { load(); });
    }
};

TEST(GltfLoader, ReadsMeshesNodeHierarchyAndMaterials) {
    QuadDocument doc;
    Scene scene = doc.load();
    SceneCounts c = scene.counts();
    EXPECT_EQ(c.objects, 2u);
    EXPECT_EQ(c.triangles, 4u);
    // The child's scale composes with its parent's translation.
    EXPECT_EQ(scene.instances[1].world_from_object.point(Vec3(1, 1, 0)), Vec3(2, 2, -2));
    const Material& m = scene.materials[size_t(scene.instances[0].material)];
    EXPECT_EQ(m.base_color, Vec3(0.5f, 0.25f, 1.0f));
    EXPECT_FLOAT_EQ(m.metallic, 0.3f);
    EXPECT_FLOAT_EQ(m.roughness, 0.6f);
    EXPECT_FALSE(m.one_sided);
    EXPECT_EQ(m.emission, Vec3(4.0f));
}

TEST(GltfLoader, StripsAndFansBecomeTriangles) {
    QuadDocument doc;
    doc.json["meshes"][0]["primitives"][0].erase("indices");
    doc.json["meshes"][0]["primitives"][0]["mode"] = 6;  // fan over 4 vertices: 2 triangles
    Scene scene = doc.load();
    EXPECT_EQ(scene.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    doc.json["meshes"][0]["primitives"][0]["mode"] = 5;  // strip: (0,1,2), (2,1,3)
    scene = doc.load();
    EXPECT_EQ(scene.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
}

TEST(GltfLoader, PointsAndLinesAreSkippedWithOneWarning) {
    QuadDocument doc;
    doc.json["meshes"][0]["primitives"][0]["mode"] = 1;
    Diagnostics diagnostics;
    Scene scene = doc.load(&diagnostics);
    EXPECT_EQ(scene.counts().objects, 0u);
    ASSERT_EQ(diagnostics.warnings.size(), 1u);
    EXPECT_NE(diagnostics.warnings[0].find("points and lines"), std::string::npos);
}

TEST(GltfLoader, ValidationErrorsNameTheGltfPath) {
    QuadDocument doc;
    doc.json["accessors"][1]["count"] = 100;
    EXPECT_NE(doc.error().find("test.gltf:accessors[1]: 100 elements do not fit"),
              std::string::npos)
        << doc.error();

    doc = QuadDocument();
    doc.json["meshes"][0]["primitives"][0]["material"] = 5;
    EXPECT_NE(doc.error().find("meshes[0].primitives[0].material"), std::string::npos)
        << doc.error();

    doc = QuadDocument();
    doc.json["bufferViews"][0]["byteLength"] = 4000;
    EXPECT_NE(doc.error().find("bufferViews[0]"), std::string::npos) << doc.error();

    doc = QuadDocument();
    doc.json["nodes"][1]["children"] = {0};
    EXPECT_NE(doc.error().find("nodes["), std::string::npos) << doc.error();

    doc = QuadDocument();
    doc.json["accessors"][0]["componentType"] = 5121;  // POSITION as bytes, no quantization
    EXPECT_NE(doc.error().find("meshes[0].primitives[0].attributes.POSITION"), std::string::npos)
        << doc.error();

    doc = QuadDocument();
    doc.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    doc.json["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    EXPECT_NE(doc.error().find("extensionsRequired"), std::string::npos) << doc.error();
}

TEST(GltfLoader, IndexOutOfRangeNamesThePrimitive) {
    QuadDocument doc;
    doc.json["accessors"][0]["count"] = 3;  // indices reach vertex 3
    EXPECT_NE(doc.error().find("meshes[0].primitives[0].indices: index 5 is 3"), std::string::npos)
        << doc.error();
}

TEST(GltfLoader, CamerasAndPunctualLights) {
    QuadDocument doc;
    doc.json["cameras"] = {
        {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"zfar", 100}}}}};
    doc.json["extensionsUsed"] = {"KHR_lights_punctual"};
    doc.json["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "spot"},
         {"intensity", 100},
         {"color", {1, 0.5, 0.25}},
         {"spot", {{"outerConeAngle", 0.5}}}}};
    doc.json["nodes"].push_back({{"camera", 0}, {"translation", {0, 1, 10}}});
    doc.json["nodes"].push_back({{"translation", {0, 5, 0}},
                                 {"rotation", {-0.7071068, 0, 0, 0.7071068}},
                                 {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    doc.json["scenes"][0]["nodes"] = {0, 2, 3};
    Scene scene = doc.load();
    ASSERT_TRUE(scene.has_camera);
    EXPECT_EQ(scene.camera.eye(), Vec3(0, 1, 10));
    EXPECT_NEAR(scene.camera.vertical_fov_degrees, glm::degrees(0.5f), 1e-4f);
    ASSERT_EQ(scene.lights.size(), 1u);
    const Light& light = scene.lights[0];
    EXPECT_EQ(light.type, LightType::kSpot);
    EXPECT_NEAR(light.intensity, 100.0f / kPi, 1e-4f);  // candela / π, DESIGN.md's convention
    EXPECT_EQ(light.attenuation, Vec3(0, 0, 1));
    EXPECT_EQ(light.position, Vec3(0, 5, 0));
    // −90° about x turns the light's −z axis to point down.
    EXPECT_NEAR(light.direction.y, -1.0f, 1e-5f);
    EXPECT_FLOAT_EQ(light.outer_cone, 0.5f);
}

TEST(GltfLoader, UnlitAndTextureTransformAreUnderstood) {
    QuadDocument doc;
    doc.json["extensionsUsed"] = {"KHR_materials_unlit"};
    doc.json["materials"][0]["extensions"]["KHR_materials_unlit"] = nlohmann::json::object();
    Scene scene = doc.load();
    EXPECT_TRUE(scene.materials[size_t(scene.instances[0].material)].unlit);
}

// KHR_texture_transform on the Khronos sample that tests it: rotation turns the UVs
// counter-clockwise in the UV map (v down), the transpose of the extension's GLSL listing
// (KhronosGroup/glTF issue 1563): (1, 0) goes to (cos r, −sin r). "All" is T · R · S.
TEST(GltfLoader, TextureTransformRotatesTheWayTheSampleExpects) {
    GLINT_REQUIRE_SHARED();
    Scene scene;
    Diagnostics diagnostics;
    load_gltf((test::shared_dir() / "assets/gltf/khronos-sample-models/TextureTransformTest/glTF/"
                                    "TextureTransformTest.gltf")
                  .string(),
              ImportOptions{}, scene, diagnostics);
    auto transform = [&](const std::string& name) {
        for (const Material& m : scene.materials)
            if (m.name == name) return m.base_color_map.uv_transform;
        ADD_FAILURE() << "no material " << name;
        return Mat3(1.0f);
    };
    const float r = 0.39269908f;
    const Vec3 rotated = transform("Rotation") * Vec3(1, 0, 1);
    EXPECT_NEAR(rotated.x, std::cos(r), 1e-6f);
    EXPECT_NEAR(rotated.y, -std::sin(r), 1e-6f);
    const Vec3 all = transform("All") * Vec3(0, 1, 1);
    EXPECT_NEAR(all.x, -0.2f + 1.5f * std::sin(0.3f), 1e-6f);
    EXPECT_NEAR(all.y, -0.1f + 1.5f * std::cos(0.3f), 1e-6f);
    const Vec3 offset = transform("Offset UV") * Vec3(0.25f, 0.25f, 1);
    EXPECT_NEAR(offset.x, 0.75f, 1e-6f);
    EXPECT_NEAR(offset.y, 0.75f, 1e-6f);
}

// Regression (tinygltf's issue 416, found again by the conformance corpus under ASan): an image
// URI that decodes to nothing made tinygltf open the base folder as a file and allocate 2^63 bytes.
TEST(GltfLoader, ImageUriNamingAFolderIsNotRead) {
    test::TempDir dir;
    std::string text =
        R"({"asset": {"version": "2.0"}, "images": [{"uri": "%!QAAAQAAA5"}, {"uri": ""}]})";
    Scene scene;
    Diagnostics diagnostics;
    try {
        load_gltf_from_memory(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "t.gltf",
                              dir.path().string(), ImportOptions{}, scene, diagnostics);
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("t.gltf", 0), 0u) << e.what();
    }
}

TEST(GltfLoader, GlbContainerErrorsNameTheByte) {
    std::vector<uint8_t> glb = {'g', 'l', 'T', 'F', 2, 0, 0, 0, 12, 0, 0, 0};
    glb[8] = 40;  // claims more bytes than there are
    Scene scene;
    Diagnostics diagnostics;
    std::string error = test::input_error_of([&] {
        load_gltf_from_memory(glb.data(), glb.size(), "t.glb", ".", ImportOptions{}, scene,
                              diagnostics);
    });
    EXPECT_NE(error.find("t.glb:GLB byte 8"), std::string::npos) << error;
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// EXT_mesh_gpu_instancing's accessors are checked like any other: a bad one is an error naming
// the node's extension, not a crash.
TEST(GltfLoader, InstancingAccessorsAreChecked) {
    GLINT_REQUIRE_SHARED();
    const std::string dir =
        (test::assets_dir() / "gltf/khronos-sample-models/SimpleInstancing/glTF").string();
    const std::string text = test::read_bytes(dir + "/SimpleInstancing.gltf");
    for (auto [from, to, words] :
         {std::tuple{"\"TRANSLATION\": 3", "\"TRANSLATION\": 99", "refers to accessor 99"},
          std::tuple{"\"ROTATION\": 4", "\"ROTATION\": 3", "wrong accessor type"},
          std::tuple{"\"SCALE\": 5", "\"SCALE\": 1", "different count"}}) {
        std::string bad = text;
        const size_t at = bad.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        bad.replace(at, std::strlen(from), to);
        Scene scene;
        Diagnostics diagnostics;
        try {
            load_gltf_from_memory(reinterpret_cast<const uint8_t*>(bad.data()), bad.size(),
                                  "i.gltf", dir, ImportOptions{}, scene, diagnostics);
            ADD_FAILURE() << "accepted " << to;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("EXT_mesh_gpu_instancing"), std::string::npos)
                << e.what();
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace glint
