#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/file_writer.h"
#include "core/memory_budget.h"
#include "core/regular_file.h"
#include "film/partial_film.h"

namespace glint {

namespace {

// Version 3: exact sums and share sets (version 2 checkpoints held double sums of a prefix).
constexpr char kMagic[8] = {'G', 'L', 'I', 'N', 'T', 'F', 'M', '3'};
// spp is at most 2²⁰; 2²² shares of values at the cap still sum without overflow.
constexpr uint32_t kMaxJobShares = 1u << 22;

class Writer {
  public:
    template <typename T>
    void put(const T& v) {
        bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    std::string bytes;
};

class Reader {
  public:
    Reader(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}
    template <typename T>
    T get() {
        T v;
        if (bytes_.size() - at_ < sizeof v) damaged("truncated");
        std::memcpy(&v, bytes_.data() + at_, sizeof v);
        at_ += sizeof v;
        return v;
    }
    size_t left() const { return bytes_.size() - at_; }
    size_t at() const { return at_; }
    [[noreturn]] void damaged(const std::string& what) const {
        throw InputError(name_, "", "damaged film (" + what + ")");
    }

  private:
    std::string_view bytes_;
    std::string name_;
    size_t at_ = 0;
};

// FNV-1a over 64-bit words (then the tail's bytes): eight times the speed of the byte-wise hash
// on films of hundreds of MiB, and still a bijection per step, so any change of one word — of
// one byte — changes the checksum.
uint64_t film_checksum(const char* data, size_t size) {
    uint64_t h = 0xCBF29CE484222325ull;
    size_t i = 0;
    for (; i + 8 <= size; i += 8) {
        uint64_t word;
        std::memcpy(&word, data + i, 8);
        h = (h ^ word) * 0x100000001B3ull;
    }
    for (; i < size; ++i) h = (h ^ uint8_t(data[i])) * 0x100000001B3ull;
    return h;
}

size_t held_pixels(const PartialFilm& film) {
    if (film.kind != ShareKind::kBands) return size_t(film.width) * size_t(film.height);
    size_t pixels = 0;
    for (uint32_t band : film.shares.shares()) {
        const auto [first, last] = band_pixels(band, film.width, film.height);
        pixels += last - first;
    }
    return pixels;
}

size_t pixel_bytes(ShareKind kind) {
    return kind == ShareKind::kBands ? sizeof(float) * 3 : sizeof(FixedPoint) * 3;
}

// |sum| ≤ shares × the cap: what the exact sums of that many values can reach, so that adding
// valid films never overflows.
bool sum_in_range(FixedPoint sum, uint64_t shares) {
    const FixedPoint bound = (FixedPoint(1) << (40 + kFixedFractionBits)) * FixedPoint(shares);
    return sum <= bound && sum >= -bound;
}

}  // namespace

std::string film_bytes(const PartialFilm& film) {
    Writer w;
    w.bytes.append(kMagic, sizeof kMagic);
    w.put(film.fingerprint);
    w.put(int32_t(film.width));
    w.put(int32_t(film.height));
    w.put(uint32_t(film.kind));
    w.put(film.job_shares);
    w.put(film.part);
    w.put(film.parts);
    w.put(film.scale);
    w.put(uint32_t(film.content));
    w.put(film.exposure);
    w.put(uint32_t(film.tone_map));
    w.put(uint32_t(film.shares.ranges().size()));
    for (ShareSet::Range r : film.shares.ranges()) {
        w.put(r.first);
        w.put(r.last);
    }
    if (film.kind == ShareKind::kBands) {
        for (uint32_t band : film.shares.shares()) {
            const auto [first, last] = band_pixels(band, film.width, film.height);
            w.bytes.append(reinterpret_cast<const char*>(film.pixels.data() + first),
                           (last - first) * sizeof(Color));
        }
    } else {
        w.bytes.append(reinterpret_cast<const char*>(film.sums.data()),
                       film.sums.size() * sizeof(FixedColor));
    }
    w.put(film_checksum(w.bytes.data(), w.bytes.size()));
    return std::move(w.bytes);
}

namespace {

// A film file's header and share ranges, checked (the checksum first, then every field before
// the size of anything is taken from the file), and where its payload lies.
struct FilmHeader {
    PartialFilm film;  // without sums or pixels
    std::string_view payload;
};

FilmHeader read_header(std::string_view bytes, const std::string& name) {
    if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        throw InputError(name, "", "not a glint film (or one of an older glint)");
    Reader r(bytes, name);
    r.get<std::array<char, 8>>();
    if (bytes.size() < 8) r.damaged("truncated");
    uint64_t stored;
    std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
    if (film_checksum(bytes.data(), bytes.size() - 8) != stored) r.damaged("checksum mismatch");

    PartialFilm film;
    film.fingerprint = r.get<uint64_t>();
    film.width = r.get<int32_t>();
    film.height = r.get<int32_t>();
    const uint32_t kind = r.get<uint32_t>();
    film.job_shares = r.get<uint32_t>();
    film.part = r.get<uint32_t>();
    film.parts = r.get<uint32_t>();
    film.scale = r.get<double>();
    const uint32_t content = r.get<uint32_t>();
    film.exposure = r.get<float>();
    const uint32_t tone_map = r.get<uint32_t>();
    if (film.width < 1 || film.height < 1 || film.width > (1 << 16) || film.height > (1 << 16))
        r.damaged("image size");
    if (kind > uint32_t(ShareKind::kBands)) r.damaged("unknown share kind");
    film.kind = ShareKind(kind);
    if (film.job_shares < 1 || film.job_shares > kMaxJobShares ||
        (film.kind == ShareKind::kBands && film.job_shares != uint32_t(band_count(film.height))))
        r.damaged("share count");
    if (film.parts < 1 || film.part >= film.parts) r.damaged("part number");
    if (!std::isfinite(film.scale) || film.scale < 0.0) r.damaged("scale");
    if (content > uint32_t(ImageContent::kDepth) || tone_map > uint32_t(ToneMap::kAces) ||
        !(std::abs(film.exposure) <= 64.0f))
        r.damaged("output settings");
    film.content = ImageContent(content);
    film.tone_map = ToneMap(tone_map);
    const uint32_t range_count = r.get<uint32_t>();
    if (range_count > film.job_shares || size_t(range_count) * 8 > r.left())
        r.damaged("share ranges");
    std::vector<ShareSet::Range> ranges(range_count);
    for (ShareSet::Range& range : ranges) {
        range.first = r.get<uint32_t>();
        range.last = r.get<uint32_t>();
    }
    // Passes past job_shares are refused too: a job of more passes writes its own count.
    if (!ShareSet::from_ranges(ranges, film.shares) || film.shares.end() > film.job_shares)
        r.damaged("share ranges");
    const size_t payload = held_pixels(film) * pixel_bytes(film.kind);
    if (r.left() != payload + 8) r.damaged("truncated or too long");
    return {std::move(film), bytes.substr(r.at(), payload)};
}

}  // namespace

ShareSet add_film(PartialFilm& into, std::string_view bytes, const std::string& name) {
    const FilmHeader header = read_header(bytes, name);
    const PartialFilm& film = header.film;
    if (into.width == 0) {  // a default film: it becomes an empty one of this job
        into = PartialFilm(film.kind, film.width, film.height, film.job_shares);
        into.fingerprint = film.fingerprint;
        into.part = film.part;
        into.parts = film.parts;
        into.content = film.content;
        into.exposure = film.exposure;
        into.tone_map = film.tone_map;
    }
    into.check_addable(film, name);
    auto damaged = [&](const std::string& what) {
        throw InputError(name, "", "damaged film (" + what + ")");
    };
    // Checked as they are added, straight from the bytes: no second copy of a large film.
    const char* data = header.payload.data();
    if (film.kind == ShareKind::kBands) {
        for (uint32_t band : film.shares.shares()) {
            const auto [first, last] = band_pixels(band, film.width, film.height);
            std::memcpy(into.pixels.data() + first, data, (last - first) * sizeof(Color));
            data += (last - first) * sizeof(Color);
            for (size_t i = first; i < last; ++i)
                if (!is_finite(into.pixels[i])) damaged("a pixel is not finite");
        }
    } else {
        const uint64_t held = film.shares.count();
        for (FixedColor& sum : into.sums) {
            FixedColor s;
            std::memcpy(&s, data, sizeof s);
            data += sizeof s;
            if (!sum_in_range(s.r, held) || !sum_in_range(s.g, held) || !sum_in_range(s.b, held))
                damaged("a sum out of range");
            sum.add(s);
        }
    }
    into.absorb(film);
    return film.shares;
}

PartialFilm film_header(std::string_view bytes, const std::string& name) {
    return read_header(bytes, name).film;
}

PartialFilm parse_film(std::string_view bytes, const std::string& name) {
    PartialFilm film;
    add_film(film, bytes, name);
    return film;
}

void save_film(const std::string& path, const PartialFilm& film) {
    write_file(path, film_bytes(film));
}

void read_film_file(const std::string& path, std::string& buffer) {
    std::error_code missing;
    if (!std::filesystem::exists(path, missing)) throw InputError(path, "", "no such film");
    require_regular_file(path);
    std::error_code error;
    const uintmax_t size = std::filesystem::file_size(path, error);
    if (error) throw InputError(path, "", "cannot read the film");
    // The file and the film it is added to.
    if (size > buffer.capacity()) check_memory_for(size_t(size) * 2, path, "reading the film");
    std::ifstream in(path, std::ios::binary);
    buffer.resize(size_t(size));
    in.read(buffer.data(), std::streamsize(buffer.size()));
    if (!in || size_t(in.gcount()) != buffer.size())
        throw InputError(path, "", "cannot read the film");
}

PartialFilm load_film(const std::string& path) {
    std::string bytes;
    read_film_file(path, bytes);
    return parse_film(bytes, path);
}

}  // namespace glint
