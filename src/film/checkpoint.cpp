#include "film/checkpoint.h"

#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/file_writer.h"
#include "core/fnv1a.h"
#include "core/regular_file.h"

namespace glint {

namespace {

// Version 2 adds the checksum; version 1 files are refused as "not a glint checkpoint".
constexpr char kMagic[8] = {'G', 'L', 'I', 'N', 'T', 'C', 'K', '2'};

struct Header {
    char magic[8];
    uint64_t fingerprint;
    int32_t width, height;
    uint32_t passes, reserved;
    uint64_t checksum;  // FNV-1a of the header (this field 0) and the sums
};

uint64_t checksum(Header h, const Accumulator& film) {
    h.checksum = 0;
    Fnv1a hash;
    hash.value(h);
    hash.bytes(film.sum.data(), film.sum.size() * sizeof(glm::dvec3));
    return hash.hash();
}

[[noreturn]] void damaged(const std::string& path, const std::string& what) {
    throw InputError(path, "", "damaged checkpoint (" + what + "); render without --resume");
}

}  // namespace

void save_checkpoint(const std::string& path, const Accumulator& film, uint64_t fingerprint) {
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.fingerprint = fingerprint;
    h.width = film.width;
    h.height = film.height;
    h.passes = film.passes;
    h.checksum = checksum(h, film);
    std::string bytes(reinterpret_cast<const char*>(&h), sizeof h);
    bytes.append(reinterpret_cast<const char*>(film.sum.data()),
                 film.sum.size() * sizeof(glm::dvec3));
    write_file(path, bytes);  // renamed into place: a kill mid-write keeps the last checkpoint
}

Accumulator load_checkpoint(const std::string& path, uint64_t fingerprint, int width, int height) {
    std::error_code missing;
    if (!std::filesystem::exists(path, missing))
        throw InputError(path, "", "no checkpoint to resume from");
    require_regular_file(path);
    const size_t expected = sizeof(Header) + size_t(width) * size_t(height) * sizeof(glm::dvec3);
    std::error_code error;
    const uintmax_t size = std::filesystem::file_size(path, error);
    std::ifstream in(path, std::ios::binary);
    if (error || !in) throw InputError(path, "", "cannot read the checkpoint");
    Header h{};
    in.read(reinterpret_cast<char*>(&h), sizeof h);
    if (!in || std::memcmp(h.magic, kMagic, sizeof kMagic) != 0)
        throw InputError(path, "", "not a glint checkpoint (or one of an older glint)");
    if (h.fingerprint != fingerprint)
        throw InputError(path, "",
                         "the checkpoint was written by a render of another scene or with other "
                         "settings; render without --resume to start again");
    // Every field against the job, before the size of anything is taken from the file.
    if (h.width != width || h.height != height)
        damaged(path, "its image is " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                          ", the render's " + std::to_string(width) + "x" + std::to_string(height));
    if (size != expected) damaged(path, "truncated or too long");
    Accumulator film(width, height);
    film.passes = h.passes;
    in.read(reinterpret_cast<char*>(film.sum.data()),
            std::streamsize(film.sum.size() * sizeof(glm::dvec3)));
    if (!in) damaged(path, "truncated");
    if (checksum(h, film) != h.checksum) damaged(path, "checksum mismatch");
    return film;
}

}  // namespace glint
