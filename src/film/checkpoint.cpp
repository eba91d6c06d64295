#include "film/checkpoint.h"

#include <cmath>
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

size_t file_size_for(int width, int height) {
    return sizeof(Header) + size_t(width) * size_t(height) * sizeof(glm::dvec3);
}

[[noreturn]] void damaged(const std::string& path, const std::string& what) {
    throw InputError(path, "", "damaged checkpoint (" + what + "); render without --resume");
}

}  // namespace

std::string checkpoint_bytes(const Accumulator& film, uint64_t fingerprint) {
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
    return bytes;
}

void save_checkpoint(const std::string& path, const Accumulator& film, uint64_t fingerprint) {
    // Renamed into place: a kill mid-write keeps the last checkpoint.
    write_file(path, checkpoint_bytes(film, fingerprint));
}

Accumulator parse_checkpoint(std::string_view bytes, const std::string& name, uint64_t fingerprint,
                             int width, int height) {
    Header h{};
    if (bytes.size() < sizeof h || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        throw InputError(name, "", "not a glint checkpoint (or one of an older glint)");
    std::memcpy(&h, bytes.data(), sizeof h);
    if (h.fingerprint != fingerprint)
        throw InputError(name, "",
                         "the checkpoint was written by a render of another scene or with other "
                         "settings; render without --resume to start again");
    // Every field against the job, before the size of anything is taken from the file.
    if (h.width != width || h.height != height)
        damaged(name, "its image is " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                          ", the render's " + std::to_string(width) + "x" + std::to_string(height));
    if (bytes.size() != file_size_for(width, height)) damaged(name, "truncated or too long");
    Accumulator film(width, height);
    film.passes = h.passes;
    std::memcpy(film.sum.data(), bytes.data() + sizeof h, film.sum.size() * sizeof(glm::dvec3));
    if (checksum(h, film) != h.checksum) damaged(name, "checksum mismatch");
    // A checksum is no proof: what would make the image NaN or a division by zero is refused too.
    if (film.passes == 0) damaged(name, "no passes");
    for (const glm::dvec3& s : film.sum)
        if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z))
            damaged(name, "a sum is not finite");
    return film;
}

Accumulator load_checkpoint(const std::string& path, uint64_t fingerprint, int width, int height) {
    std::error_code missing;
    if (!std::filesystem::exists(path, missing))
        throw InputError(path, "", "no checkpoint to resume from");
    require_regular_file(path);
    // Never read more than the job's checkpoint can be: the file's size decides nothing.
    const size_t limit = file_size_for(width, height) + 1;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot read the checkpoint");
    std::string bytes(limit, '\0');
    in.read(bytes.data(), std::streamsize(limit));
    if (in.bad()) throw InputError(path, "", "cannot read the checkpoint");
    bytes.resize(size_t(in.gcount()));
    return parse_checkpoint(bytes, path, fingerprint, width, height);
}

}  // namespace glint
