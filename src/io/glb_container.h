#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace glint {

// Checks a GLB container (header and chunk layout) before tinygltf reads it, because tinygltf
// trusts the lengths it finds there. Throws InputError naming `source` and the byte offset.
void validate_glb_container(const uint8_t* data, size_t size, const std::string& source);

bool has_glb_magic(const uint8_t* data, size_t size);

// The JSON chunk of a GLB that validate_glb_container accepted, and its BIN chunk's length (-1
// when it has none).
struct GlbChunks {
    std::string_view json;
    long long bin_length;
};
GlbChunks glb_chunks(const uint8_t* data, size_t size);

}  // namespace glint
