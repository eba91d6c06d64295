#include "film/partial_film.h"

#include <algorithm>

#include "core/error.h"

namespace glint {

namespace {

const char* share_noun(ShareKind kind) {
    return kind == ShareKind::kPasses ? "passes" : kind == ShareKind::kLanes ? "lanes" : "bands";
}

// Band `band`'s rows of `from` into `to` (both whole frames).
void copy_band(const std::vector<Color>& from, std::vector<Color>& to, uint32_t band, int width,
               int height) {
    const auto [first, last] = band_pixels(band, width, height);
    std::copy(from.begin() + ptrdiff_t(first), from.begin() + ptrdiff_t(last),
              to.begin() + ptrdiff_t(first));
}

}  // namespace

PartialFilm::PartialFilm(ShareKind k, int w, int h, uint32_t total)
    : kind(k), width(w), height(h), job_shares(total) {
    const size_t n = size_t(w) * size_t(h);
    if (kind == ShareKind::kBands)
        pixels.assign(n, Color(0.0f));
    else
        sums.assign(n, FixedColor{});
}

void PartialFilm::add_share(uint32_t share, const Image& image) {
    for (size_t i = 0; i < sums.size(); ++i) sums[i].add(image.pixels[i]);
    shares.insert(share);
}

void PartialFilm::add_band(uint32_t share, const Image& frame) {
    copy_band(frame.pixels, pixels, share, width, height);
    shares.insert(share);
}

void PartialFilm::check_addable(const PartialFilm& other, const std::string& name) const {
    auto refuse = [&](const std::string& why) { throw InputError(name, "", why); };
    if (other.fingerprint != fingerprint || other.kind != kind)
        refuse("is a part of another job (another scene, method, seed or settings)");
    if (other.width != width || other.height != height)
        refuse("is a part of a " + std::to_string(other.width) + "x" +
               std::to_string(other.height) + " render, the others' is " + std::to_string(width) +
               "x" + std::to_string(height));
    // Passes may be added to a finished render (a job of more spp); lanes and bands may not.
    if (kind != ShareKind::kPasses && other.job_shares != job_shares)
        refuse("is a part of a job of " + std::to_string(other.job_shares) + " " +
               share_noun(kind) + ", the others' has " + std::to_string(job_shares));
    if (other.content != content || other.exposure != exposure || other.tone_map != tone_map)
        refuse("is a part of a job with other output settings (exposure, tone map)");
    // An empty film (a farm's before its first chunk) takes the scale of what it is given.
    if (kind == ShareKind::kLanes && !shares.empty() && other.scale != scale)
        refuse("is a part of a job with another normalisation (another spp or bootstrap)");
    if (other.shares.intersects(shares))
        refuse("repeats " + std::string(share_noun(kind)) + " " +
               other.shares.minus(other.shares.minus(shares)).describe() +
               " that another part holds");
}

void PartialFilm::absorb(const PartialFilm& other) {
    job_shares = std::max(job_shares, other.job_shares);
    if (shares.empty()) scale = other.scale;
    shares.insert(other.shares);
}

void PartialFilm::add(const PartialFilm& other, const std::string& name) {
    check_addable(other, name);
    if (kind == ShareKind::kBands) {
        for (uint32_t band : other.shares.shares())
            copy_band(other.pixels, pixels, band, width, height);
    } else {
        for (size_t i = 0; i < sums.size(); ++i) sums[i].add(other.sums[i]);
    }
    absorb(other);
}

ShareSet PartialFilm::missing(uint32_t job_passes) const {
    const uint32_t total =
        kind == ShareKind::kPasses ? std::max(job_shares, job_passes) : job_shares;
    return ShareSet::all(total).minus(shares);
}

Image PartialFilm::image() const {
    Image out(width, height);
    out.content = content;
    if (kind == ShareKind::kBands) {
        out.pixels = pixels;
        return out;
    }
    const double s = kind == ShareKind::kLanes
                         ? scale
                         : (shares.count() > 0 ? 1.0 / double(shares.count()) : 0.0);
    for (size_t i = 0; i < sums.size(); ++i) out.pixels[i] = sums[i].scaled(s);
    return out;
}

}  // namespace glint
