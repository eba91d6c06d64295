#include "film/partial_film.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "support/test_support.h"

// Exact sums (any order, any split: the same bits), share sets, and the film file against every
// corruption of one byte.

namespace glint {
namespace {

constexpr uint64_t kFingerprint = 0x1234'5678'9abc'def0ull;

Image noise_image(int w, int h, uint32_t seed) {
    std::mt19937 rng(seed);
    std::lognormal_distribution<float> radiance(0.0f, 3.0f);  // fireflies among small values
    Image image(w, h);
    for (Color& c : image.pixels) c = Color(radiance(rng), radiance(rng) * 1e-6f, radiance(rng));
    return image;
}

PartialFilm pass_film(const ShareSet& passes, uint32_t job) {
    PartialFilm film(ShareKind::kPasses, 3, 2, job);
    film.fingerprint = kFingerprint;
    for (uint32_t p : passes.shares()) film.add_share(p, noise_image(3, 2, p));
    return film;
}

TEST(ExactSum, FloatsConvertExactlyWhereTheGridHoldsThem) {
    for (float v : {0.0f, 1.0f, -1.0f, 0.7f, 3.0e-12f, 1234567.0f, 1.0e12f, -5.5e-7f}) {
        EXPECT_EQ(from_fixed(to_fixed(v)), double(v)) << v;
    }
    EXPECT_EQ(to_fixed(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(from_fixed(to_fixed(std::numeric_limits<float>::infinity())),
              double(kFixedMagnitudeCap));
    EXPECT_EQ(from_fixed(to_fixed(-3.0e30f)), -double(kFixedMagnitudeCap));
    EXPECT_EQ(to_fixed(1.0e-30f), 0);  // below the grid
    EXPECT_EQ(to_fixed(std::numeric_limits<float>::denorm_min()), 0);
}

TEST(ExactSum, PartsInAnyOrderGiveTheSameBits) {
    const PartialFilm whole = pass_film(ShareSet::all(24), 24);
    for (uint32_t parts : {2u, 3u, 7u}) {
        std::vector<PartialFilm> pieces;
        for (uint32_t k = 0; k < parts; ++k)
            pieces.push_back(pass_film(ShareSet::interleaved(0, 24, k, parts), 24));
        PartialFilm merged = pieces.back();
        for (uint32_t k = 0; k + 1 < parts; ++k) merged.add(pieces[k], "piece");
        EXPECT_EQ(merged.shares, whole.shares);
        EXPECT_EQ(merged.sums, whole.sums) << parts << " parts";
        Image a = merged.image(), b = whole.image();
        EXPECT_EQ(0, std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * 12));
    }
}

TEST(ShareSets, InterleavedPartsCoverTheJobOnce) {
    for (uint32_t parts : {1u, 2u, 3u, 7u, 40u}) {
        ShareSet all;
        uint64_t total = 0;
        for (uint32_t k = 0; k < parts; ++k) {
            ShareSet part = ShareSet::interleaved(5, 37, k, parts);
            EXPECT_FALSE(all.intersects(part));
            total += part.count();
            all.insert(part);
        }
        EXPECT_EQ(total, 32u);
        EXPECT_EQ(all, ShareSet::range(5, 37));
    }
    ShareSet odd = ShareSet::interleaved(0, 10, 1, 2);
    EXPECT_EQ(odd.describe(), "1, 3, 5, 7, 9");
    EXPECT_EQ(ShareSet::all(10).minus(odd), ShareSet::interleaved(0, 10, 0, 2));
    EXPECT_TRUE(odd.contains(7));
    EXPECT_FALSE(odd.contains(8));
    EXPECT_EQ(ShareSet::all(10).minus(ShareSet::range(2, 5)).describe(), "0..1, 5..9");
}

TEST(PartialFilms, RepeatedSharesOrOtherJobsAreRefused) {
    PartialFilm a = pass_film(ShareSet::range(0, 4), 8);
    PartialFilm b = pass_film(ShareSet::range(3, 8), 8);
    EXPECT_NE(test::input_error_of([&] { a.add(b, "b.glintfilm"); }).find("repeats passes 3"),
              std::string::npos);
    b = pass_film(ShareSet::range(4, 8), 8);
    b.fingerprint ^= 1;
    EXPECT_NE(test::input_error_of([&] { a.add(b, "b.glintfilm"); }).find("another job"),
              std::string::npos);
    EXPECT_EQ(a.missing(8).describe(), "4..7");
}

TEST(PartialFilms, BytesReadBackToTheSameFilm) {
    const PartialFilm film = pass_film(ShareSet::interleaved(0, 9, 1, 3), 9);
    PartialFilm back = parse_film(film_bytes(film), "f");
    EXPECT_EQ(back.shares, film.shares);
    EXPECT_EQ(back.sums, film.sums);
    EXPECT_EQ(back.fingerprint, film.fingerprint);

    PartialFilm bands(ShareKind::kBands, 5, 40, 3);
    bands.add_band(1, noise_image(5, 40, 3));
    PartialFilm bands_back = parse_film(film_bytes(bands), "b");
    EXPECT_EQ(bands_back.pixels, bands.pixels);
    EXPECT_EQ(film_bytes(bands).size(),
              film_bytes(PartialFilm(ShareKind::kBands, 5, 40, 3)).size() + 8 +
                  16 * 5 * 12);  // one range, sixteen rows
}

// A farm's film starts empty and takes the scale of the first lanes it is given (a regression:
// it was compared with the empty film's 0 and refused).
TEST(PartialFilms, AnEmptyFilmTakesTheScaleOfItsFirstLanes) {
    PartialFilm lanes(ShareKind::kLanes, 3, 2, 8), more = lanes, collected = lanes;
    lanes.scale = more.scale = 0.25;
    lanes.add_share(1, noise_image(3, 2, 1));
    more.add_share(4, noise_image(3, 2, 4));
    collected.add(lanes, "lanes");
    collected.add(more, "more");
    EXPECT_EQ(collected.scale, 0.25);
    more.scale = 0.5;
    EXPECT_NE(test::input_error_of([&] { lanes.add(more, "m"); }).find("normalisation"),
              std::string::npos);
}

// FNV-1a changes with any one byte, and the header fields are checked as well: no change of a
// single byte anywhere is read as a film.
TEST(PartialFilms, EveryOneByteCorruptionIsRefused) {
    const std::string good = film_bytes(pass_film(ShareSet::range(1, 3), 4));
    for (size_t at = 0; at < good.size(); ++at)
        for (int flip : {0x01, 0x80, 0xff}) {
            std::string bad = good;
            bad[at] = char(bad[at] ^ flip);
            EXPECT_FALSE(test::input_error_of([&] { parse_film(bad, "f"); }).empty())
                << "byte " << at << " xor " << flip;
        }
}

// A checksum is no proof: ranges past the job and sums that could overflow are refused too.
TEST(PartialFilms, FieldsThatAChecksumWouldLetThroughAreRefused) {
    PartialFilm film = pass_film(ShareSet::range(0, 2), 2);
    film.sums[3].g = FixedPoint(1) << 120;
    EXPECT_NE(test::input_error_of([&] { parse_film(film_bytes(film), "f"); }).find("out of range"),
              std::string::npos);
    film = pass_film(ShareSet::range(0, 2), 2);
    film.job_shares = 1;  // holds pass 1 of a one-pass job
    EXPECT_NE(test::input_error_of([&] { parse_film(film_bytes(film), "f"); }).find("share ranges"),
              std::string::npos);
    EXPECT_NE(test::input_error_of([&] {
                  parse_film("GLINTCK2 an old checkpoint", "f");
              }).find("not a glint film"),
              std::string::npos);
}

}  // namespace
}  // namespace glint
