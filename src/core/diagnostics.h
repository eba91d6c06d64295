#pragma once

#include <string>
#include <vector>

#include "core/error.h"

namespace glint {

// Warnings from loaders (a skipped animation, a missing texture): kept, not printed, so the
// caller decides where they go and tests can check them. Each is one printable line, as errors
// are: names from a file can hold anything.
struct Diagnostics {
    std::vector<std::string> warnings;

    void warn(const std::string& message) { warnings.push_back(printable_line(message, 600)); }
};

}  // namespace glint
