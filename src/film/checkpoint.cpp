#include "film/checkpoint.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace glint {

namespace {

constexpr char kMagic[8] = {'G', 'L', 'I', 'N', 'T', 'C', 'K', '1'};

struct Header {
    char magic[8];
    uint64_t fingerprint;
    int32_t width, height;
    uint32_t passes, reserved;
};

}  // namespace

void save_checkpoint(const std::string& path, const Accumulator& film, uint64_t fingerprint) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        Header h{};
        std::memcpy(h.magic, kMagic, sizeof kMagic);
        h.fingerprint = fingerprint;
        h.width = film.width;
        h.height = film.height;
        h.passes = film.passes;
        out.write(reinterpret_cast<const char*>(&h), sizeof h);
        out.write(reinterpret_cast<const char*>(film.sum.data()),
                  std::streamsize(film.sum.size() * sizeof(glm::dvec3)));
        out.flush();
        if (!out) throw InputError(temporary, "", "cannot write the checkpoint");
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) throw InputError(path, "", "cannot replace the checkpoint: " + error.message());
}

Accumulator load_checkpoint(const std::string& path, uint64_t fingerprint) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "no checkpoint to resume from");
    Header h{};
    in.read(reinterpret_cast<char*>(&h), sizeof h);
    if (!in || std::memcmp(h.magic, kMagic, sizeof kMagic) != 0)
        throw InputError(path, "", "not a glint checkpoint");
    if (h.fingerprint != fingerprint)
        throw InputError(path, "",
                         "the checkpoint was written by a render of another scene or with other "
                         "settings; render without --resume to start again");
    if (h.width <= 0 || h.height <= 0 || h.width > (1 << 16) || h.height > (1 << 16))
        throw InputError(path, "", "damaged checkpoint (image size)");
    Accumulator film(h.width, h.height);
    film.passes = h.passes;
    in.read(reinterpret_cast<char*>(film.sum.data()),
            std::streamsize(film.sum.size() * sizeof(glm::dvec3)));
    if (!in || in.peek() != std::char_traits<char>::eof())
        throw InputError(path, "", "damaged checkpoint (truncated or too long)");
    return film;
}

}  // namespace glint
