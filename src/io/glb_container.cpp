#include "io/glb_container.h"

#include <cstring>

#include "core/error.h"

namespace glint {

namespace {

constexpr uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

uint32_t read_u32(const uint8_t* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);  // GLB is little-endian, as is every machine glint builds for
    return v;
}

[[noreturn]] void fail(const std::string& source, size_t offset, const std::string& what) {
    throw InputError(source, "GLB byte " + std::to_string(offset), what);
}

}  // namespace

bool has_glb_magic(const uint8_t* data, size_t size) {
    return size >= 4 && read_u32(data) == kMagic;
}

void validate_glb_container(const uint8_t* data, size_t size, const std::string& source) {
    if (size < 12) fail(source, 0, "file ends inside the 12-byte GLB header");
    if (read_u32(data) != kMagic) fail(source, 0, "not a GLB file (bad magic)");
    if (read_u32(data + 4) != 2)
        fail(source, 4, "unsupported GLB version " + std::to_string(read_u32(data + 4)));
    uint32_t length = read_u32(data + 8);
    if (length != size)
        fail(source, 8,
             "header says " + std::to_string(length) + " bytes, the file has " +
                 std::to_string(size));

    size_t offset = 12;
    int chunk_index = 0;
    bool seen_bin = false;
    while (offset < size) {
        if (size - offset < 8) fail(source, offset, "file ends inside a chunk header");
        uint32_t chunk_length = read_u32(data + offset);
        uint32_t chunk_type = read_u32(data + offset + 4);
        if (chunk_length % 4 != 0) fail(source, offset, "chunk length is not a multiple of 4");
        if (chunk_length > size - offset - 8)
            fail(source, offset, "chunk runs past the end of the file");
        if (chunk_index == 0 && chunk_type != kJsonChunk)
            fail(source, offset, "the first chunk must be JSON");
        if (chunk_type == kJsonChunk) {
            if (chunk_index != 0) fail(source, offset, "a second JSON chunk");
            if (chunk_length == 0) fail(source, offset, "the JSON chunk is empty");
            if (chunk_length >= 3 && std::memcmp(data + offset + 8, "\xEF\xBB\xBF", 3) == 0)
                fail(source, offset + 8, "JSON must not start with a byte order mark");
        } else if (chunk_index == 1 && chunk_type != kBinChunk) {
            fail(source, offset,
                 "the second chunk must be BIN; chunks of other types may only follow it");
        } else if (chunk_type == kBinChunk) {
            if (seen_bin) fail(source, offset, "a second BIN chunk");
            if (chunk_index != 1)
                fail(source, offset, "the BIN chunk must directly follow the JSON chunk");
            seen_bin = true;
        }
        offset += 8 + size_t(chunk_length);
        ++chunk_index;
    }
    if (chunk_index == 0) fail(source, 12, "no JSON chunk");
}

GlbChunks glb_chunks(const uint8_t* data, size_t size) {
    GlbChunks out{{}, -1};
    for (size_t offset = 12; offset + 8 <= size;) {
        const uint32_t length = read_u32(data + offset), type = read_u32(data + offset + 4);
        if (type == kJsonChunk)
            out.json = std::string_view(reinterpret_cast<const char*>(data) + offset + 8, length);
        else if (type == kBinChunk)
            out.bin_length = length;
        offset += 8 + size_t(length);
    }
    return out;
}

}  // namespace glint
