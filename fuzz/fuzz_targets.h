#pragma once

#include <span>
#include <string_view>

namespace glint {

// What each libFuzzer harness does with one input, shared with the regression test that replays
// every finding (tests/data/fuzz/<target>/). Bad input must end in InputError; anything else — a
// crash, a sanitizer report, another exception, or a trap where a target checks a property of
// what it read — is a bug.
struct FuzzTarget {
    const char* name;  // the harness is <name>_fuzzer, its findings tests/data/fuzz/<name>/
    const char* what;
    void (*run)(std::string_view input);
};

std::span<const FuzzTarget> fuzz_targets();
const FuzzTarget* find_fuzz_target(std::string_view name);  // nullptr when there is none

}  // namespace glint
