#pragma once

#include <string>
#include <vector>

namespace glint {

// Warnings from loaders (a skipped animation, a missing texture): kept, not printed, so the
// caller decides where they go and tests can check them.
struct Diagnostics {
    std::vector<std::string> warnings;

    void warn(std::string message) { warnings.push_back(std::move(message)); }
};

}  // namespace glint
