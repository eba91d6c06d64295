#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "fuzz_targets.h"
#include "support/cli_run.h"

// Every input the fuzzers (scripts/fuzz.sh) ever found crashing, hanging or breaking a property,
// kept in tests/data/fuzz/<target>/ and fed to its target exactly as the harness feeds it: it
// must load or throw InputError. Run under the asan preset, a memory error fails the test too.

namespace glint {
namespace {

namespace fs = std::filesystem;

const fs::path kFindings = fs::path(GLINT_SOURCE_DIR) / "tests/data/fuzz";

TEST(FuzzRegressions, EachFindingLoadsOrFailsWithInputError) {
    size_t files = 0;
    for (const auto& folder : fs::directory_iterator(kFindings)) {
        const FuzzTarget* target = find_fuzz_target(folder.path().filename().string());
        ASSERT_NE(target, nullptr) << "no fuzz target is named after " << folder.path();
        for (const auto& entry : fs::directory_iterator(folder.path())) {
            SCOPED_TRACE(entry.path().string());
            ++files;
            try {
                target->run(test::read_bytes(entry.path().string()));
            } catch (const InputError&) {
            }
        }
    }
    EXPECT_GT(files, 0u);
}

}  // namespace
}  // namespace glint
