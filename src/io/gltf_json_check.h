#pragma once

#include <string>
#include <string_view>

namespace glint {

// The structure of a glTF document's JSON that tinygltf checks with messages of its own — some
// without a place, some on two lines ("'uri' is missing from non binary glTF file buffer.") —
// checked first, so that every complaint names the file and the glTF path: the JSON itself
// (syntax, numbers, nesting, members given twice; line and column), `asset`, the top-level
// arrays and their objects, buffers (`uri`: a relative file that exists or a base64 data URI;
// only a GLB's first buffer may leave it out, and then the BIN chunk must hold `byteLength`),
// buffer views' `buffer` and `byteStride`, accessors' `type` and `bufferView`, images' source,
// primitives' accessors, the required members of cameras, lights and animations.
// validate_gltf_document checks the rest once tinygltf has read the document.
// `bin_chunk` is a GLB's BIN chunk size (-1: none, or not a GLB); `base_dir` is where relative
// URIs point.
void check_gltf_json(std::string_view text, const std::string& source, bool binary,
                     long long bin_chunk, const std::string& base_dir);

}  // namespace glint
