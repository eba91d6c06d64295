#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "film/checkpoint.h"
#include "support/test_support.h"

// The checkpoint format against every corruption of one byte and against sums that a checksum
// alone would let through.

namespace glint {
namespace {

constexpr uint64_t kFingerprint = 0x1234'5678'9abc'def0ull;

Accumulator small_film() {
    Accumulator film(3, 2);
    film.passes = 7;
    for (size_t i = 0; i < film.sum.size(); ++i)
        film.sum[i] = glm::dvec3(double(i), 0.5 * double(i), 1.0 / double(i + 1));
    return film;
}

TEST(Checkpoint, BytesReadBackToTheSameFilm) {
    const Accumulator film = small_film();
    Accumulator back = parse_checkpoint(checkpoint_bytes(film, kFingerprint), "c", kFingerprint,
                                        film.width, film.height);
    EXPECT_EQ(back.passes, film.passes);
    EXPECT_EQ(back.sum, film.sum);
}

// FNV-1a changes with any one byte, and the header fields are checked before it: no change of a
// single byte anywhere resumes.
TEST(Checkpoint, EveryOneByteCorruptionIsRefused) {
    const Accumulator film = small_film();
    const std::string good = checkpoint_bytes(film, kFingerprint);
    for (size_t at = 0; at < good.size(); ++at)
        for (int flip : {0x01, 0x80, 0xff}) {
            std::string bad = good;
            bad[at] = char(bad[at] ^ flip);
            EXPECT_FALSE(test::input_error_of([&] {
                             parse_checkpoint(bad, "c", kFingerprint, film.width, film.height);
                         }).empty())
                << "byte " << at << " xor " << flip;
        }
}

TEST(Checkpoint, NoPassesOrSumsThatAreNotFiniteAreRefusedDespiteAGoodChecksum) {
    Accumulator film = small_film();
    film.passes = 0;
    EXPECT_NE(test::input_error_of([&] {
                  parse_checkpoint(checkpoint_bytes(film, kFingerprint), "c", kFingerprint,
                                   film.width, film.height);
              }).find("no passes"),
              std::string::npos);
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), HUGE_VAL}) {
        film = small_film();
        film.sum[4].y = bad;
        EXPECT_NE(test::input_error_of([&] {
                      parse_checkpoint(checkpoint_bytes(film, kFingerprint), "c", kFingerprint,
                                       film.width, film.height);
                  }).find("not finite"),
                  std::string::npos);
    }
}

}  // namespace
}  // namespace glint
