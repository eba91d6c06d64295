#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/gltf_loader.h"
#include "io/json_scene_loader.h"
#include "io/obj_loader.h"
#include "render/render_options.h"
#include "support/test_support.h"

// Every input the fuzzers (scripts/fuzz.sh) found crashing or hanging, kept in tests/data/fuzz/
// and fed to its loader the way the fuzz harness feeds it: it must load or throw InputError. Run
// under the asan preset, a memory error fails the test too.

namespace glint {
namespace {

namespace fs = std::filesystem;

void load_like_the_fuzzer(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::string name = path.filename().string();
    Scene scene;
    Diagnostics diagnostics;
    if (name.rfind("gltf-", 0) == 0)
        load_gltf_from_memory(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), name,
                              "/nonexistent", ImportOptions{}, scene, diagnostics);
    else if (name.rfind("obj-", 0) == 0)
        load_obj_from_string(bytes, name, "/nonexistent", ImportOptions{}, scene, diagnostics);
    else if (name.rfind("json-", 0) == 0) {
        RenderSection section;
        load_json_scene_from_string(bytes, name, "/nonexistent", scene, diagnostics, &section);
        RenderSettings settings = read_render_settings(section);
        report_unused_render_keys(section, settings, diagnostics);
    } else
        FAIL() << "fuzz regression files are named gltf-*, obj-* or json-*: " << name;
}

TEST(FuzzRegressions, EachFindingLoadsOrFailsWithInputError) {
    size_t files = 0;
    for (const auto& entry :
         fs::directory_iterator(fs::path(GLINT_SOURCE_DIR) / "tests/data/fuzz")) {
        SCOPED_TRACE(entry.path().string());
        ++files;
        try {
            load_like_the_fuzzer(entry.path());
        } catch (const InputError&) {
        }
    }
    EXPECT_GT(files, 0u);
}

}  // namespace
}  // namespace glint
