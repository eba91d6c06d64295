#include <gtest/gtest.h>

#include <cstring>

#include "render/renderer.h"
#include "shading/sampling.h"
#include "support/physical_test_scenes.h"
#include "trace/mlt_renderer.h"
#include "trace/mlt_sampler.h"

// Metropolis light transport: the primary-sample mutations against their distributions, and
// the images against `path` — brightness (the bootstrap's normalisation), regions (where the
// chains spend their mutations), the white furnace — and determinism.

namespace glint {
namespace {

using test::channel_stats;
using test::cornell;

constexpr float kSigma = 0.01f;

// Offset from a to b on the unit circle the numbers wrap around.
float wrapped_offset(float a, float b) {
    float d = b - a;
    return d - std::round(d);
}

std::vector<float> halves(int n) { return std::vector<float>(size_t(n), 0.5f); }

TEST(MltSampler, RejectedProposalsLeaveTheStateWhereItWas) {
    MltSampler samples(halves(1), Rng(1, 2), kSigma, 0.0f);
    double squares = 0.0;
    const int proposals = 4000;
    for (int i = 0; i < proposals; ++i) {
        samples.start_iteration();
        float d = wrapped_offset(0.5f, samples.next_1d());
        squares += double(d) * d;
        samples.reject();
    }
    // Every proposal is one small step from 0.5: its deviation stays sigma.
    EXPECT_NEAR(std::sqrt(squares / proposals), kSigma, 0.1 * kSigma);
}

TEST(MltSampler, AcceptedSmallStepsWalkWithDeviationSigmaTimesRootOfSteps) {
    const int dims = 400, steps = 100;
    MltSampler samples(halves(dims), Rng(3, 4), kSigma, 0.0f);
    std::vector<float> last(static_cast<size_t>(dims));
    for (int i = 0; i < steps; ++i) {
        samples.start_iteration();
        for (float& v : last) v = samples.next_1d();
        samples.accept();
    }
    double squares = 0.0;
    for (float v : last) squares += std::pow(wrapped_offset(0.5f, v), 2.0);
    const float expected = kSigma * std::sqrt(float(steps));
    EXPECT_NEAR(std::sqrt(squares / dims), expected, 0.1 * expected);
}

// Numbers a path did not ask for catch up on all the small steps they missed at once.
TEST(MltSampler, NumbersNotDrawnForAWhileGetTheStepsTheyMissed) {
    const int dims = 400, steps = 100;
    MltSampler samples(halves(dims), Rng(5, 6), kSigma, 0.0f);
    for (int i = 0; i < steps - 1; ++i) {
        samples.start_iteration();
        samples.next_1d();  // only the first number
        samples.accept();
    }
    samples.start_iteration();
    double squares = 0.0;
    samples.next_1d();
    for (int d = 1; d < dims; ++d)
        squares += std::pow(wrapped_offset(0.5f, samples.next_1d()), 2.0);
    const float expected = kSigma * std::sqrt(float(steps));
    EXPECT_NEAR(std::sqrt(squares / (dims - 1)), expected, 0.1 * expected);
}

TEST(MltSampler, LargeStepsDrawUniformNumbers) {
    MltSampler samples(halves(2), Rng(7, 8), kSigma, 1.0f);
    double sum = 0.0, sum2 = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        samples.start_iteration();
        float u = samples.next_1d();
        ASSERT_TRUE(u >= 0.0f && u < 1.0f);
        sum += u;
        sum2 += double(u) * u;
        samples.reject();
    }
    EXPECT_NEAR(sum / n, 0.5, 0.01);
    EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 0.005);
}

double brightness(const Image& image) {
    double sum = 0.0;
    for (const Color& c : image.pixels) sum += luminance(c);
    return sum / double(image.pixels.size());
}

// MLT against path tracing on the Cornell box: the mean brightness (the bootstrap's
// normalisation) within 1 %, and the mean of the image below the ceiling and of each of 4 × 4
// regions (where the chains spend their mutations) within four standard errors, from the spread
// of four MLT renders with different seeds and from two path renders.
TEST(Mlt, AgreesWithPathTracingOnTheCornellBox) {
    GLINT_REQUIRE_SHARED();
    test::SceneJob path = cornell(40, 512, "path");
    Image path1 = render(path, 0, nullptr);
    path.settings.seed = 5;
    Image path2 = render(path, 0, nullptr);
    test::SceneJob mlt = cornell(40, 32, "mlt");
    mlt.settings.mlt.bootstrap_samples = 200000;
    std::vector<Image> chains;
    double mlt_brightness = 0.0;
    const int renders = 4;
    for (int i = 0; i < renders; ++i) {
        mlt.settings.seed = uint64_t(100 + i);
        chains.push_back(render(mlt, 0, nullptr));
        mlt_brightness += brightness(chains.back()) / renders;
    }
    const double expected = 0.5 * (brightness(path1) + brightness(path2));
    EXPECT_NEAR(mlt_brightness, expected, 0.01 * expected);

    const int size = path.settings.width, cell = size / 4;
    auto compare = [&](int x0, int y0, int x1, int y1, const std::string& where) {
        for (int c = 0; c < 3; ++c) {
            test::Stats p = test::two_render_mean(path1, path2, c, x0, y0, x1, y1);
            double sum = 0.0, sum2 = 0.0;
            for (const Image& image : chains) {
                double m = channel_stats(image, c, x0, y0, x1, y1).mean;
                sum += m;
                sum2 += m * m;
            }
            double mean = sum / renders;
            double error = std::sqrt(std::max(0.0, sum2 / renders - mean * mean) / (renders - 1));
            EXPECT_NEAR(mean, p.mean, 4.0 * std::hypot(error, p.error) + 1e-5)
                << where << " channel " << c;
        }
    };
    compare(0, size / 4, size, size, "below the ceiling");
    for (int ry = 0; ry < 4; ++ry)
        for (int rx = 0; rx < 4; ++rx)
            compare(rx * cell, ry * cell, (rx + 1) * cell, (ry + 1) * cell,
                    "region " + std::to_string(rx) + "," + std::to_string(ry));
}

TEST(Mlt, WhiteFurnaceGivesEmissionOverOneMinusAlbedo) {
    const Color emission(0.3f, 0.6f, 1.0f);
    const float albedo = 0.7f;
    Image image = render(test::furnace_scene(albedo, emission, "mlt"), 0, nullptr);
    for (int c = 0; c < 3; ++c) {
        double expected = emission[c] / (1.0 - albedo);
        EXPECT_NEAR(channel_stats(image, c).mean, expected, 0.01 * expected) << c;
    }
}

TEST(Mlt, ImagesAreIdenticalForOneAndTwoThreads) {
    GLINT_REQUIRE_SHARED();
    for (PixelFilter filter : {PixelFilter::kBox, PixelFilter::kGaussian}) {
        test::SceneJob scene = cornell(32, 4, "mlt");
        scene.settings.filter = filter;
        scene.settings.mlt.bootstrap_samples = 5000;
        scene.settings.mlt.chains = 37;  // not a multiple of the lanes
        Image one = render(scene, 1, nullptr), two = render(scene, 2, nullptr);
        EXPECT_EQ(
            0, std::memcmp(one.pixels.data(), two.pixels.data(), one.pixels.size() * sizeof(Color)))
            << name_of(kPixelFilterNames, filter);
        scene.settings.seed = 9;
        Image other = render(scene, 1, nullptr);
        EXPECT_NE(0, std::memcmp(one.pixels.data(), other.pixels.data(),
                                 one.pixels.size() * sizeof(Color)));
    }
}

// Ctrl-C between rounds keeps the image so far, scaled by the mutations it made: as bright as a
// finished render (the furnace's emission / (1 − albedo)), only noisier.
TEST(Mlt, AStoppedRenderIsAsBrightAsAFinishedOne) {
    const Color emission(0.3f, 0.6f, 1.0f);
    const float albedo = 0.7f;
    test::SceneJob scene = test::furnace_scene(albedo, emission, "mlt");
    scene.settings.samples_per_pixel = 64;
    ProgressiveOptions options;
    int asked = 0;
    options.stop_requested = [&] { return ++asked == 8; };  // asked after every round
    RenderStatus status;
    Image image = test::render(scene, 0, nullptr, AcceleratorKind::kEmbree, options, &status);
    EXPECT_FALSE(status.complete);
    EXPECT_EQ(status.done, "8 of 64 rounds of mutations");
    for (int c = 0; c < 3; ++c) {
        double expected = emission[c] / (1.0 - albedo);
        EXPECT_NEAR(channel_stats(image, c).mean, expected, 0.02 * expected) << c;
    }
}

// With no light anywhere no bootstrap path has a contribution: the image is black, at once.
TEST(Mlt, ASceneWithoutLightIsBlack) {
    test::SceneJob scene = test::furnace_scene(0.5f, Color(0.0f), "mlt");
    Image image = render(scene, 0, nullptr);
    for (const Color& c : image.pixels) ASSERT_EQ(c, Color(0.0f));
}

}  // namespace
}  // namespace glint
