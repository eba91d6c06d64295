// One libFuzzer harness per fuzz target, chosen when it is built (GLINT_FUZZ_TARGET).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const glint::FuzzTarget* target = glint::find_fuzz_target(GLINT_FUZZ_TARGET);
    if (!target) __builtin_trap();
    try {
        target->run(std::string_view(reinterpret_cast<const char*>(data), size));
    } catch (const glint::InputError&) {
    }
    return 0;
}
