// Multisampling against a brute-force oracle: each sample of each pixel tested in double
// precision against every triangle, the nearest covering one's colour taken, and the samples
// averaged. With flat colours, shading once per pixel changes nothing, so the rasterizer's
// resolved frame must be the oracle's, whichever path (deferred, forward, blended) drew it.
#include "raster/msaa.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "raster/rasterizer.h"

namespace glint {
namespace {

constexpr int kWidth = 53, kHeight = 41;

// Corners given in pixels (position.xy, y down) and w (position.z); the colour is the vertex's.
// Positions on the 1/256 grid and w a power of two survive the viewport transform exactly.
struct ScreenShader {
    static constexpr int kVaryings = 3;
    bool forward = false;  // colour and coverage, without promising coverage: drawn forward
    float alpha = 1.0f;    // below 1: blended, without writing depth
    ClipVertex vertex(const VertexInput& in) const {
        const float w = in.position.z;
        const Vec2 ndc(2.0f * in.position.x / float(kWidth) - 1.0f,
                       1.0f - 2.0f * in.position.y / float(kHeight));
        return {Vec4(ndc * w, 0.0f, w), {{in.color.x, in.color.y, in.color.z}}};
    }
    bool always_covers() const { return !forward && alpha == 1.0f; }
    bool writes_depth() const { return alpha == 1.0f; }
    Vec4 pixel(const Fragment& f) const {
        return Vec4(f.varyings.v[0], f.varyings.v[1], f.varyings.v[2], alpha);
    }
};

struct ScreenTriangle2D {
    Vec2 p[3];
    float w[3];
    Color color;
    bool forward = false;
    float alpha = 1.0f;
};

std::vector<ScreenTriangle2D> random_triangles(uint64_t seed, int count) {
    Rng rng(seed, 11);
    const float ws[] = {0.5f, 1.0f, 2.0f, 4.0f};
    auto on_grid = [](float v) { return std::round(v * 256.0f) / 256.0f; };
    std::vector<ScreenTriangle2D> triangles;
    for (int i = 0; i < count; ++i) {
        ScreenTriangle2D t;
        const float size = i % 5 == 0 ? 30.0f : 6.0f;
        const Vec2 centre(rng.next_float() * kWidth, rng.next_float() * kHeight);
        for (int k = 0; k < 3; ++k) {
            t.p[k] = Vec2(on_grid(centre.x + (rng.next_float() - 0.5f) * size),
                          on_grid(centre.y + (rng.next_float() - 0.5f) * size));
            t.w[k] = ws[rng.next_u32() % 4];
        }
        t.color = Color(rng.next_float(), rng.next_float(), rng.next_float());
        t.forward = i % 3 == 1;
        t.alpha = i % 7 == 3 ? 0.5f : 1.0f;
        triangles.push_back(t);
    }
    return triangles;
}

// The rasterizer's frame: one draw per triangle, in order, both faces.
Image rasterize(const std::vector<ScreenTriangle2D>& triangles, int samples, Color background) {
    std::vector<std::vector<VertexInput>> meshes;
    const std::vector<uint32_t> indices = {0, 1, 2};
    for (const ScreenTriangle2D& t : triangles) {
        std::vector<VertexInput>& mesh = meshes.emplace_back();
        for (int k = 0; k < 3; ++k)
            mesh.push_back({Vec3(t.p[k], t.w[k]), Vec3(0, 0, 1), Vec2(0.0f), t.color});
    }
    FrameBuffer target(kWidth, kHeight, background, samples);
    Rasterizer rasterizer(target);
    for (size_t i = 0; i < triangles.size(); ++i)
        rasterizer.draw(ScreenShader{triangles[i].forward, triangles[i].alpha},
                        DrawMesh{&meshes[i], &indices}, CullMode::kNone);
    rasterizer.finish(&background);
    return target.color;
}

// The oracle's frame; false where a sample lies exactly on an edge or two surfaces' depths there
// are too close to call (the fill rule and float rounding decide those).
struct Oracle {
    Image image{kWidth, kHeight};
    std::vector<bool> decided;
};

Oracle brute_force(const std::vector<ScreenTriangle2D>& triangles, int samples, Color background) {
    Oracle oracle;
    oracle.decided.assign(size_t(kWidth) * kHeight, true);
    const std::span<const SampleOffset> pattern = msaa_pattern(samples);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const size_t at = size_t(y) * kWidth + size_t(x);
            glm::dvec3 sum(0.0);
            for (const SampleOffset& o : pattern) {
                const double px = x + 0.5 + double(o.x) / kSubpixel,
                             py = y + 0.5 + double(o.y) / kSubpixel;
                glm::dvec3 color(background);
                double nearest = 0.0;  // 1/w; 0: nothing
                for (const ScreenTriangle2D& t : triangles) {
                    double e[3];
                    for (int k = 0; k < 3; ++k) {
                        const Vec2 a = t.p[(k + 1) % 3], b = t.p[(k + 2) % 3];
                        e[k] = (double(b.x) - a.x) * (py - a.y) - (double(b.y) - a.y) * (px - a.x);
                    }
                    const double area = e[0] + e[1] + e[2];
                    if (area == 0.0) continue;
                    if (e[0] == 0.0 || e[1] == 0.0 || e[2] == 0.0) oracle.decided[at] = false;
                    const double s = area > 0.0 ? 1.0 : -1.0;
                    if (e[0] * s < 0.0 || e[1] * s < 0.0 || e[2] * s < 0.0) continue;
                    double inv_w = 0.0;
                    for (int k = 0; k < 3; ++k) inv_w += e[k] / area / t.w[k];
                    if (std::abs(inv_w - nearest) < 1e-4 * inv_w) oracle.decided[at] = false;
                    if (inv_w <= nearest) continue;
                    color = glm::mix(color, glm::dvec3(t.color), double(t.alpha));
                    if (t.alpha == 1.0f) nearest = inv_w;
                }
                sum += color;
            }
            oracle.image.pixels[at] = Color(sum / double(samples));
        }
    return oracle;
}

TEST(Msaa, ResolvedFramesAreTheMeanOfTheSamplesNearestSurfaces) {
    const Color background(0.1f, 0.2f, 0.3f);
    for (int samples : {1, 2, 4, 8})
        for (uint64_t seed : {1, 2, 3}) {
            SCOPED_TRACE(testing::Message() << samples << " samples, seed " << seed);
            const std::vector<ScreenTriangle2D> triangles = random_triangles(seed, 60);
            const Image image = rasterize(triangles, samples, background);
            const Oracle oracle = brute_force(triangles, samples, background);
            int decided = 0;
            for (size_t i = 0; i < image.pixels.size(); ++i) {
                if (!oracle.decided[i]) continue;
                ++decided;
                const Color d = glm::abs(image.pixels[i] - oracle.image.pixels[i]);
                EXPECT_LE(std::max({d.x, d.y, d.z}), 1e-5f)
                    << "pixel " << i % kWidth << ", " << i / kWidth << ": " << image.pixels[i].x
                    << " against " << oracle.image.pixels[i].x;
            }
            EXPECT_GT(decided, int(image.pixels.size()) * 9 / 10);
        }
}

// An edge through a column of pixel centres: each pattern has half its samples on either side,
// and the resolve averages linear values (not their display encoding).
TEST(Msaa, AnEdgeThroughTheCentresCoversHalfOfEveryPattern) {
    const Color white(1.0f), black(0.0f);
    const std::vector<ScreenTriangle2D> square = {
        {{Vec2(-5, -5), Vec2(20.5f, -5), Vec2(20.5f, 50)}, {1, 1, 1}, white},
        {{Vec2(-5, -5), Vec2(20.5f, 50), Vec2(-5, 50)}, {1, 1, 1}, white}};
    for (int samples : {2, 4, 8}) {
        const Image image = rasterize(square, samples, black);
        for (int y = 0; y < kHeight; ++y) {
            EXPECT_EQ(image.at(19, y).x, 1.0f);
            EXPECT_EQ(image.at(20, y).x, 0.5f) << samples << " samples, row " << y;
            EXPECT_EQ(image.at(21, y).x, 0.0f);
        }
    }
}

// A pixel is shaded at its centre when the triangle covers it (interior pixels are the
// one-sample frame's, bit for bit) and otherwise at a sample the triangle covers, never
// extrapolated past its corners.
TEST(Msaa, PixelsAreShadedInsideTheTriangle) {
    std::vector<VertexInput> mesh = {
        {Vec3(3.3f, 2.1f, 1.0f), Vec3(0, 0, 1), Vec2(0.0f), Color(1, 0, 0)},
        {Vec3(49.7f, 9.6f, 2.0f), Vec3(0, 0, 1), Vec2(0.0f), Color(0, 1, 0)},
        {Vec3(12.2f, 38.9f, 0.5f), Vec3(0, 0, 1), Vec2(0.0f), Color(0, 0, 1)}};
    const std::vector<uint32_t> indices = {0, 1, 2};
    auto frame = [&](int samples, bool forward) {
        FrameBuffer target(kWidth, kHeight, Color(0.0f), samples);
        Rasterizer rasterizer(target);
        rasterizer.draw(ScreenShader{forward}, DrawMesh{&mesh, &indices}, CullMode::kNone);
        const Color background(0.0f);
        rasterizer.finish(&background);
        return target.color;
    };
    for (bool forward : {false, true}) {
        const Image one = frame(1, forward), eight = frame(8, forward);
        int interior = 0;
        for (size_t i = 0; i < one.pixels.size(); ++i) {
            const Color c = eight.pixels[i];
            EXPECT_GE(std::min({c.x, c.y, c.z}), 0.0f);
            EXPECT_LE(c.x + c.y + c.z, 1.0f + 1e-5f);
            // Interior: the colours sum to 1 only where every sample is covered.
            if (c.x + c.y + c.z > 1.0f - 1e-6f && one.pixels[i] != Color(0.0f)) {
                ++interior;
                EXPECT_EQ(c, one.pixels[i]);
            }
        }
        EXPECT_GT(interior, 400);
    }
}

TEST(Msaa, TheSameOnAnyThreadCount) {
    const std::vector<ScreenTriangle2D> triangles = random_triangles(9, 400);
    const Color background(0.5f);
    Image one, two;
    tbb::task_arena(1).execute([&] { one = rasterize(triangles, 8, background); });
    tbb::task_arena(2).execute([&] { two = rasterize(triangles, 8, background); });
    EXPECT_EQ(one.pixels, two.pixels);
}

}  // namespace
}  // namespace glint
