// libFuzzer harness for glint's JSON scene format, the render settings included (read by the
// render layer's option table). Bad input must end in InputError; anything else (a crash, a
// sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/json_scene_loader.h"
#include "render/render_options.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    glint::Scene scene;
    glint::Diagnostics diagnostics;
    glint::RenderSection section;
    try {
        glint::load_json_scene_from_string(std::string(reinterpret_cast<const char*>(data), size),
                                           "fuzz.json", "/nonexistent", scene, diagnostics,
                                           &section);
        glint::RenderSettings settings = glint::read_render_settings(section);
        glint::report_unused_render_keys(section, settings, diagnostics);
    } catch (const glint::InputError&) {
    }
    return 0;
}
