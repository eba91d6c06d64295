#include "film/pixel_filter.h"
#include "film/splat.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "support/test_support.h"

namespace glint {
namespace {

TEST(PixelFilter, WeightsIntegrateToOne) {
    for (PixelFilter f : {PixelFilter::kBox, PixelFilter::kGaussian}) {
        double sum = 0.0;
        const int n = 30000;
        for (int i = 0; i < n; ++i)
            sum += filter_weight_1d(f, -2.0f + 4.0f * (i + 0.5f) / n) * 4.0 / n;
        EXPECT_NEAR(sum, 1.0, 1e-3);
    }
}

// Filter importance sampling draws offsets with the filter's own density: compare histograms.
TEST(PixelFilter, SampledOffsetsFollowTheFilter) {
    for (PixelFilter f : {PixelFilter::kBox, PixelFilter::kGaussian}) {
        constexpr int kBins = 12, kSamples = 200000;
        std::vector<double> histogram(kBins, 0.0);
        Rng rng(1, 2);
        for (int i = 0; i < kSamples; ++i) {
            Vec2 d = sample_filter_offset(f, Vec2(rng.next_float(), rng.next_float()));
            ASSERT_LE(std::fabs(d.x), kGaussianRadius);
            int bin = int((d.x + 1.5f) / 3.0f * kBins);
            histogram[size_t(std::clamp(bin, 0, kBins - 1))] += 1.0;
        }
        for (int b = 0; b < kBins; ++b) {
            double expected = 0.0;
            for (int i = 0; i < 100; ++i)
                expected += filter_weight_1d(f, -1.5f + 3.0f * (b + (i + 0.5f) / 100.0f) / kBins) *
                            (3.0 / kBins / 100.0);
            EXPECT_NEAR(histogram[size_t(b)] / kSamples, expected, 0.004) << b;
        }
    }
}

// The point filter puts every camera sample through the pixel centre (how the rasterizer
// samples) and a splat on the pixel it falls in.
TEST(PixelFilter, PointSamplesThePixelCentreAndSplatsToTheNearestPixel) {
    for (Vec2 u : {Vec2(0.0f), Vec2(0.999f, 0.25f), Vec2(0.5f)})
        EXPECT_EQ(sample_filter_offset(PixelFilter::kPoint, u), Vec2(0.0f));
    Image film(4, 4);
    add_splat(film, PixelFilter::kPoint, 2.9f, 1.1f, Color(1.0f));
    EXPECT_EQ(film.at(2, 1), Color(1.0f));
    float total = 0.0f;
    for (const Color& c : film.pixels) total += c.x;
    EXPECT_EQ(total, 1.0f);
}

TEST(PixelFilter, UnknownNamesAreErrors) {
    std::string error = test::input_error_of(
        [] { parse_named(kPixelFilterNames, "mitchell", "filter", "f.json", "/render/filter"); });
    EXPECT_NE(
        error.find(
            "f.json:/render/filter: unknown filter 'mitchell' (available: box, gaussian, point)"),
        std::string::npos)
        << error;
}

}  // namespace
}  // namespace glint
