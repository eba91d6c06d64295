// libFuzzer harness for the OBJ loader. Bad input must end in InputError; anything else (a crash,
// a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/obj_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    glint::Scene scene;
    glint::Diagnostics diagnostics;
    try {
        glint::load_obj_from_string(std::string(reinterpret_cast<const char*>(data), size),
                                    "fuzz.obj", "/nonexistent", glint::ImportOptions{}, scene,
                                    diagnostics);
    } catch (const glint::InputError&) {
    }
    return 0;
}
