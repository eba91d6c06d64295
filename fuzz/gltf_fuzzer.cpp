// libFuzzer harness for the glTF loader (.gltf text and .glb binary). Bad input must end in
// InputError; anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "io/gltf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    glint::Scene scene;
    glint::Diagnostics diagnostics;
    try {
        // No folder to find external files in: the input is all there is.
        glint::load_gltf_from_memory(data, size, "fuzz.gltf", "/nonexistent",
                                     glint::ImportOptions{}, scene, diagnostics);
    } catch (const glint::InputError&) {
    }
    return 0;
}
