#pragma once

#include <cstddef>
#include <string>

namespace glint {

// Throws InputError ("out of memory while <doing>: it needs about N MiB, M MiB are left")
// when `bytes` more would not fit in this process's address-space limit (ulimit -v) or in the
// machine's physical memory. For allocations that a file's size decides, checked before they
// are made: some libraries cannot unwind out of memory cleanly (nlohmann's JSON destructor
// allocates, and a bad_alloc there ends the process).
void check_memory_for(size_t bytes, const std::string& file, const std::string& doing);

}  // namespace glint
