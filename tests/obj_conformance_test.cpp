#include <gtest/gtest.h>

#include <filesystem>

#include "io/obj_loader.h"
#include "support/test_support.h"

// Every OBJ file of the third-party corpora in ../shared/assets either loads or fails with a
// message naming it; the deliberately malformed ones fail.

namespace glint {
namespace {

namespace fs = std::filesystem;

std::string load_error(const fs::path& path) {
    Scene scene;
    Diagnostics diagnostics;
    return test::input_error_of(
        [&] { load_obj(path.string(), ImportOptions{}, scene, diagnostics); });
}

TEST(ObjConformance, EveryFileLoadsOrFailsWithAMessage) {
    GLINT_REQUIRE_SHARED();
    size_t files = 0, failures = 0;
    for (const auto& entry : fs::recursive_directory_iterator(test::assets_dir() / "obj")) {
        if (entry.path().extension() != ".obj") continue;
        SCOPED_TRACE(entry.path().string());
        ++files;
        std::string error = load_error(entry.path());
        if (error.empty()) continue;
        ++failures;
        EXPECT_EQ(error.rfind(entry.path().string(), 0), 0u) << error;
    }
    EXPECT_GT(files, 100u);
    EXPECT_GT(failures, 0u);
}

TEST(ObjConformance, MalformedFilesFail) {
    GLINT_REQUIRE_SHARED();
    fs::path assets = test::assets_dir() / "obj";
    for (const char* bad : {"assimp/invalid/malformed.obj", "assimp/invalid/malformed2.obj",
                            "tinyobjloader/models/invalid-face-definition.obj",
                            "magnum-ObjImporter/invalid-numbers.obj",
                            "tinyobjloader/models/invalid-relative-vertex-index.obj"}) {
        SCOPED_TRACE(bad);
        EXPECT_NE(load_error(assets / bad), "");
    }
}

TEST(ObjConformance, StanfordBunnyLoadsWhole) {
    GLINT_REQUIRE_SHARED();
    Scene scene;
    Diagnostics diagnostics;
    load_obj((test::assets_dir() / "obj/common-3d-test-models/stanford-bunny.obj").string(),
             ImportOptions{}, scene, diagnostics);
    EXPECT_EQ(scene.counts().triangles, 69451u);
}

}  // namespace
}  // namespace glint
