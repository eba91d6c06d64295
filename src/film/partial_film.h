#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "film/exact_sum.h"
#include "film/image.h"
#include "film/share_set.h"
#include "film/tone_map.h"

namespace glint {

// What a job is cut into, so that its parts can render apart and add up to the one image.
enum class ShareKind : uint8_t {
    kPasses,  // progressive methods: pass p of spp; image = sum / passes held
    kLanes,   // Metropolis: the chains of splat lane l; image = sum × scale
    kBands,   // the others: rows [kBandRows·b, kBandRows·(b + 1)); image = the bands' pixels
};

inline constexpr int kBandRows = 16;

// The part of one render that a film holds: which shares, what they add up to, and the job's
// fingerprint (scene and settings), so that only parts of one job are ever added. A progressive
// render's checkpoint is one (the passes so far), as is a farm's part (`--part K/N`) and what
// `glint merge` adds up. Sums are exact (film/exact_sum.h): any split, in any order, gives the
// image of one uninterrupted render bit for bit.
struct PartialFilm {
    uint64_t fingerprint = 0;  // the job's, without the pass count (so passes can be added later)
    ShareKind kind = ShareKind::kPasses;
    int width = 0, height = 0;
    uint32_t job_shares = 0;       // of the whole job: spp, lanes or bands
    uint32_t part = 0, parts = 1;  // which `--part K/N` made it (messages only)
    double scale = 0.0;            // kLanes: what the sum is multiplied by
    // How the job's image is written (not what it is): the merge writes what the render would.
    ImageContent content = ImageContent::kRadiance;
    float exposure = 0.0f;
    ToneMap tone_map = ToneMap::kClamp;
    ShareSet shares;               // held
    std::vector<FixedColor> sums;  // kPasses, kLanes: one per pixel
    std::vector<Color> pixels;     // kBands: one per pixel, those of held bands

    PartialFilm() = default;
    PartialFilm(ShareKind kind, int width, int height, uint32_t job_shares);

    // Pass or lane `share`: adds its image (pixels are summed).
    void add_share(uint32_t share, const Image& image);
    // Band `share`: its rows of `frame` (a whole frame).
    void add_band(uint32_t share, const Image& frame);
    // Throws InputError naming `name` unless `other` is of the same job and shares nothing.
    void add(const PartialFilm& other, const std::string& name);
    // add's checks, against `other`'s header.
    void check_addable(const PartialFilm& other, const std::string& name) const;
    // add's bookkeeping once `other`'s sums or rows are in: its shares, job size and scale.
    void absorb(const PartialFilm& other);
    // The shares of the whole job that it lacks (for passes, below `job_passes`).
    ShareSet missing(uint32_t job_passes) const;
    Image image() const;  // with `content`
};

// How many bands an image `height` tall has, and the pixels [first, last) of band `band`.
inline int band_count(int height) { return (height + kBandRows - 1) / kBandRows; }
inline std::pair<size_t, size_t> band_pixels(uint32_t band, int width, int height) {
    const size_t first_row = size_t(band) * kBandRows;
    const size_t last_row = std::min(first_row + kBandRows, size_t(height));
    return {first_row * size_t(width), last_row * size_t(width)};
}

// The file (.glintfilm): header, share ranges, the held sums or rows, and an FNV-1a checksum.
std::string film_bytes(const PartialFilm& film);
// Throws InputError naming `name` for anything but a well-formed film: bad magic, checksum,
// sizes, ranges outside the job, sums that would overflow.
PartialFilm parse_film(std::string_view bytes, const std::string& name);
// The film's header and shares, checked, without its sums or rows.
PartialFilm film_header(std::string_view bytes, const std::string& name);
// The film in `bytes` added to `into` (a default-constructed film becomes it), checked as
// parse_film and add do; its shares.
ShareSet add_film(PartialFilm& into, std::string_view bytes, const std::string& name);
// A film file's bytes into `buffer`, whose memory is reused from file to file.
void read_film_file(const std::string& path, std::string& buffer);
// Written to a temporary file and renamed, so a kill mid-write keeps what was there.
void save_film(const std::string& path, const PartialFilm& film);
// A file larger than this machine's memory allows is refused before it is read.
PartialFilm load_film(const std::string& path);

}  // namespace glint
