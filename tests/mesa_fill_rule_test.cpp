// glint's "gl" fill rule against Mesa itself (llvmpipe through OSMesa): a jittered mesh whose
// shared edges run through pixel centres — horizontal, vertical and slanted — drawn with one
// flat colour per triangle by both; every pixel must go to the same triangle. Under the "d3d"
// rule the horizontal edges' pixels go to the other triangle, so the comparison can fail.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <vector>

#include "core/rng.h"
#include "raster/rasterizer.h"

namespace glint {
namespace {

constexpr int kSize = 64;

struct Triangle {
    Vec2 p[3];  // pixels, y down from the image's top
};

// A grid of 4-pixel cells whose corners sit on pixel centres, moved by multiples of 1/16 pixel
// (exact for both rasterizers' sub-pixel grids); every other row keeps its y so that its edges
// stay horizontal and through centres.
std::vector<Triangle> jittered_mesh(uint64_t seed) {
    Rng rng(seed, 1);
    const int n = 15;
    std::vector<Vec2> corner;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            auto step = [&] { return float(int(rng.next_u32() % 17) - 8) / 16.0f; };
            const bool border = i == 0 || j == 0 || i == n || j == n;
            const float dx = border || i % 3 == 0 ? 0.0f : step();
            const float dy = border || j % 2 == 0 ? 0.0f : step();
            corner.push_back(Vec2(2.5f + 4.0f * float(i) + dx, 2.5f + 4.0f * float(j) + dy));
        }
    std::vector<Triangle> mesh;
    auto at = [&](int i, int j) { return corner[size_t(j * (n + 1) + i)]; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const bool flip = (i + j) % 2 == 1;
            if (flip) {
                mesh.push_back({{at(i, j), at(i + 1, j), at(i, j + 1)}});
                mesh.push_back({{at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}});
            } else {
                mesh.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1)}});
                mesh.push_back({{at(i, j), at(i + 1, j + 1), at(i, j + 1)}});
            }
        }
    return mesh;
}

Vec2 ndc(Vec2 pixel) { return Vec2(2.0f * pixel.x / kSize - 1.0f, 1.0f - 2.0f * pixel.y / kSize); }

// Which triangle (1-based; 0: none) each pixel shows, rows from the top.
std::vector<int> mesa_owners(const std::vector<Triangle>& mesh) {
    std::vector<unsigned char> buffer(size_t(kSize) * kSize * 4);
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    EXPECT_NE(context, nullptr);
    if (!context) return {};
    EXPECT_TRUE(OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    glViewport(0, 0, kSize, kSize);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (size_t t = 0; t < mesh.size(); ++t) {
        const int id = int(t) + 1;
        glColor3ub(GLubyte(id & 255), GLubyte(id >> 8), 0);
        for (Vec2 p : mesh[t].p) glVertex2f(ndc(p).x, ndc(p).y);
    }
    glEnd();
    glFinish();
    GLint y_up = 1;
    OSMesaGetIntegerv(OSMESA_Y_UP, &y_up);
    std::vector<int> owner(size_t(kSize) * kSize);
    for (int row = 0; row < kSize; ++row)
        for (int x = 0; x < kSize; ++x) {
            const int source = y_up ? kSize - 1 - row : row;
            const unsigned char* c = &buffer[size_t(source * kSize + x) * 4];
            owner[size_t(row * kSize + x)] = c[0] | (c[1] << 8);
        }
    OSMesaDestroyContext(context);
    return owner;
}

struct ConstantShader {
    static constexpr int kVaryings = 0;
    float id;
    ClipVertex vertex(const VertexInput& in) const { return {Vec4(in.position, 1.0f), {}}; }
    Color pixel(const Fragment&) const { return Color(id); }
};

std::vector<int> glint_owners(const std::vector<Triangle>& mesh, FillRule rule) {
    FrameBuffer target(kSize, kSize, Color(0.0f));
    Rasterizer rasterizer(target, Rasterizer::kDefaultTileSize, rule);
    std::vector<std::vector<VertexInput>> corners(mesh.size());
    const std::vector<uint32_t> indices = {0, 1, 2};
    for (size_t t = 0; t < mesh.size(); ++t) {
        for (Vec2 p : mesh[t].p) corners[t].push_back({Vec3(ndc(p), 0.5f), Vec3(0, 0, 1), Vec2(0)});
        rasterizer.draw(ConstantShader{float(t + 1)}, DrawMesh{&corners[t], &indices},
                        CullMode::kNone);
    }
    rasterizer.finish();
    std::vector<int> owner;
    for (const Color& c : target.color.pixels) owner.push_back(int(c.x));
    return owner;
}

size_t differing(const std::vector<int>& a, const std::vector<int>& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

TEST(MesaFillRule, TheGlRuleGivesEveryPixelToTheTriangleMesaGivesItTo) {
    for (uint64_t seed : {1, 2, 3}) {
        const std::vector<Triangle> mesh = jittered_mesh(seed);
        const std::vector<int> mesa = mesa_owners(mesh);
        ASSERT_EQ(mesa.size(), size_t(kSize) * kSize);
        EXPECT_EQ(differing(glint_owners(mesh, FillRule::kBottomLeft), mesa), 0u)
            << "seed " << seed;
        // The top-left rule gives the horizontal edges' centres to the triangles above them.
        EXPECT_GT(differing(glint_owners(mesh, FillRule::kTopLeft), mesa), 100u) << "seed " << seed;
    }
}

}  // namespace
}  // namespace glint
