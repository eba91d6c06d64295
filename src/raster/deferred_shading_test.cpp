// The rasterizer shades opaque draws deferred (a depth pass that skips hidden and empty 8×8
// blocks, then each pixel shaded once). It must give exactly the image and depth of drawing
// every fragment forward in submission order, which is what it does for draws it cannot defer;
// the same shader, told to go forward, is the oracle.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <vector>

#include "core/rng.h"
#include "raster/rasterizer.h"

namespace glint {
namespace {

// Positions are clip space already (w from the normal's x, so depth varies in perspective);
// the colour is the varyings. `forward` makes the shader return coverage 1 without promising
// it, which the rasterizer must draw fragment by fragment.
struct SoupShader {
    static constexpr int kVaryings = 3;
    bool forward = false;
    std::atomic<int>* shaded = nullptr;
    ClipVertex vertex(const VertexInput& in) const {
        const float w = in.normal.x;
        return {Vec4(in.position * w, w), {{in.uv.x, in.uv.y, in.color.x}}};
    }
    bool always_covers() const { return !forward; }
    Vec4 pixel(const Fragment& f) const {
        if (shaded) shaded->fetch_add(1, std::memory_order_relaxed);
        return Vec4(f.varyings.v[0], f.varyings.v[1], f.varyings.v[2], 1.0f);
    }
};

// Blended over what is there, without writing depth.
struct GlassShader {
    static constexpr int kVaryings = 1;
    ClipVertex vertex(const VertexInput& in) const {
        const float w = in.normal.x;
        return {Vec4(in.position * w, w), {{in.uv.x}}};
    }
    bool writes_depth() const { return false; }
    Vec4 pixel(const Fragment& f) const { return Vec4(f.varyings.v[0], 0.2f, 0.9f, 0.4f); }
};

// Discards every other column of pixels and writes depth where it draws.
struct FenceShader {
    static constexpr int kVaryings = 1;
    ClipVertex vertex(const VertexInput& in) const {
        const float w = in.normal.x;
        return {Vec4(in.position * w, w), {{in.uv.x}}};
    }
    Vec4 pixel(const Fragment& f) const {
        const float stripes = f.varyings.v[0] * 40.0f;
        return Vec4(0.9f, 0.9f, 0.1f, int(stripes) % 2 == 0 ? 1.0f : 0.0f);
    }
};

struct Soup {
    std::vector<VertexInput> vertices;
    std::vector<std::vector<uint32_t>> draws;  // the indices of each draw
};

// Random triangles of every size over and beyond a 97×61 screen, at random depths, and
// clusters of triangles coplanar with, or a hair in front of, big ones drawn before them —
// where a block's farthest depth and a triangle's nearest are closest.
Soup random_soup(uint64_t seed, int draws, int per_draw) {
    Soup soup;
    Rng rng(seed, 7);
    auto corner = [&](Vec2 xy, float depth, float w) {
        soup.vertices.push_back({Vec3(xy, depth), Vec3(w, 0, 0),
                                 Vec2(rng.next_float(), rng.next_float()),
                                 Color(rng.next_float())});
    };
    for (int d = 0; d < draws; ++d) {
        std::vector<uint32_t>& indices = soup.draws.emplace_back();
        for (int t = 0; t < per_draw; ++t) {
            const float size = t % 7 == 0 ? 2.5f : (t % 3 == 0 ? 0.6f : 0.08f);
            const Vec2 centre(rng.next_float() * 2.4f - 1.2f, rng.next_float() * 2.4f - 1.2f);
            const float depth = rng.next_float() * 1.8f - 0.9f;
            const bool flat = t % 5 == 0;  // same w at every corner: equal 1/w over the triangle
            const int clone = t % 11 == 0 && t > 0 ? 1 + int(rng.next_float() * 2.0f) : 0;
            const uint32_t first = uint32_t(soup.vertices.size());
            for (int k = 0; k < 3; ++k) {
                const Vec2 offset(rng.next_float() - 0.5f, rng.next_float() - 0.5f);
                corner(centre + size * offset, depth, flat ? 2.0f : 0.5f + 3.0f * rng.next_float());
            }
            indices.insert(indices.end(), {first, first + 1, first + 2});
            // A copy of the triangle before (clone 1: the same depths; clone 2: a hair nearer).
            if (clone > 0) {
                const uint32_t copy = uint32_t(soup.vertices.size());
                for (int k = 0; k < 3; ++k) {
                    VertexInput v = soup.vertices[first + uint32_t(k)];
                    if (clone == 2) v.normal.x *= 1.0f - 1e-6f;
                    v.uv = Vec2(rng.next_float());
                    soup.vertices.push_back(v);
                }
                indices.insert(indices.end(), {copy, copy + 1, copy + 2});
            }
        }
    }
    return soup;
}

// Two layers of quads whose corners are pixel centres, each split along a diagonal, with a
// different w at every corner: every shared edge and every diagonal runs through a row, column
// or line of pixel centres, where the depth pass takes 1/w a step inside the triangle instead
// of the plane's value (TrianglePixels::inverse_w_inside_edges).
Soup centre_grid(uint64_t seed) {
    Soup soup;
    Rng rng(seed, 11);
    const int width = 97, height = 61;
    auto centre = [](int pixel, int size) {
        return (float(pixel) + 0.5f) / float(size) * 2.0f - 1.0f;
    };
    for (int layer = 0; layer < 2; ++layer) {
        std::vector<uint32_t>& indices = soup.draws.emplace_back();
        const int step = 5 + layer * 2;
        for (int y = 0; y + step < height; y += step)
            for (int x = 0; x + step < width; x += step) {
                const uint32_t first = uint32_t(soup.vertices.size());
                for (const auto& [dx, dy] : {std::pair{0, 0}, {step, 0}, {step, step}, {0, step}})
                    soup.vertices.push_back(
                        {Vec3(centre(x + dx, width), centre(y + dy, height), 0.1f * float(layer)),
                         Vec3(0.5f + 3.0f * rng.next_float(), 0, 0),
                         Vec2(rng.next_float(), rng.next_float()), Color(rng.next_float())});
                if ((x + y) % 2 == 0)
                    indices.insert(indices.end(),
                                   {first, first + 1, first + 2, first, first + 2, first + 3});
                else
                    indices.insert(indices.end(),
                                   {first, first + 1, first + 3, first + 1, first + 2, first + 3});
            }
    }
    return soup;
}

// Draws the soup (with the glass and the fence between its draws when `mixed`) in one frame.
FrameBuffer draw_soup(const Soup& soup, bool forward, bool mixed, int tile_size,
                      std::atomic<int>* shaded = nullptr) {
    FrameBuffer target(97, 61, Color(0.1f, 0.2f, 0.3f));
    Rasterizer rasterizer(target, tile_size);
    for (size_t d = 0; d < soup.draws.size(); ++d) {
        const DrawMesh mesh{&soup.vertices, &soup.draws[d]};
        rasterizer.draw(SoupShader{forward, shaded}, mesh, CullMode::kNone);
        if (mixed && d % 3 == 1) rasterizer.draw(GlassShader{}, mesh, CullMode::kNone);
        if (mixed && d % 3 == 2) rasterizer.draw(FenceShader{}, mesh, CullMode::kNone);
    }
    rasterizer.finish();
    return target;
}

void expect_same(const FrameBuffer& a, const FrameBuffer& b) {
    ASSERT_EQ(a.color.pixels.size(), b.color.pixels.size());
    for (size_t i = 0; i < a.color.pixels.size(); ++i) {
        ASSERT_EQ(0, std::memcmp(&a.color.pixels[i], &b.color.pixels[i], sizeof(Color)))
            << "colour of pixel " << i % 97 << ", " << i / 97;
        ASSERT_EQ(0, std::memcmp(&a.inverse_w[i], &b.inverse_w[i], sizeof(float)))
            << "depth of pixel " << i % 97 << ", " << i / 97;
    }
}

TEST(DeferredShading, GivesExactlyTheImageOfDrawingEveryFragmentInOrder) {
    for (uint64_t seed = 1; seed <= 6; ++seed)
        for (int tile_size : {8, 32, 64}) {
            const Soup soup = random_soup(seed, 6, 60);
            const FrameBuffer forward = draw_soup(soup, true, false, tile_size);
            expect_same(draw_soup(soup, false, false, tile_size), forward);
            // Not a trivial comparison: the soup covers most of the screen in many colours.
            size_t drawn = 0;
            for (float inv_w : forward.inverse_w) drawn += inv_w > 0.0f;
            ASSERT_GT(drawn, forward.inverse_w.size() * 3 / 4);
        }
}

TEST(DeferredShading, PixelCentresOnEdgesGetTheDepthOfDrawingForward) {
    for (uint64_t seed = 1; seed <= 3; ++seed)
        for (int tile_size : {8, 32, 64}) {
            const Soup grid = centre_grid(seed);
            expect_same(draw_soup(grid, false, false, tile_size),
                        draw_soup(grid, true, false, tile_size));
        }
}

TEST(DeferredShading, BlendedAndDiscardingDrawsBetweenOpaqueOnesKeepTheirPlace) {
    for (uint64_t seed = 1; seed <= 4; ++seed) {
        const Soup soup = random_soup(seed, 9, 40);
        expect_same(draw_soup(soup, false, true, 32), draw_soup(soup, true, true, 32));
    }
}

TEST(DeferredShading, ShadesEachPixelOnceWhereForwardShadesEveryFragmentInFront) {
    const Soup soup = random_soup(5, 6, 60);
    std::atomic<int> deferred{0}, forward{0};
    const FrameBuffer image = draw_soup(soup, false, false, 32, &deferred);
    draw_soup(soup, true, false, 32, &forward);
    int drawn = 0;
    for (float inv_w : image.inverse_w) drawn += inv_w > 0.0f;
    EXPECT_EQ(deferred.load(), drawn);
    EXPECT_GT(forward.load(), drawn + drawn / 4);  // the soup is layers deep
}

}  // namespace
}  // namespace glint
