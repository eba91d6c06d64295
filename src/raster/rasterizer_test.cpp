#include "raster/rasterizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <set>
#include <vector>

#include "core/rng.h"

#include "raster/raster_renderer.h"
#include "render/renderer.h"
#include "support/test_support.h"
#include "trace/camera_rays.h"

namespace glint {
namespace {

// Passes clip-space positions straight through (w = 1) and shows the first varying.
struct PassThroughShader {
    static constexpr int kVaryings = 1;
    ClipVertex vertex(const VertexInput& in) const {
        return {Vec4(in.position, 1.0f), {{in.uv.x}}};
    }
    Color pixel(const Fragment& f) const { return Color(f.varyings.v[0]); }
};

// A grid of triangles over the screen, every edge shared. Drawn one by one, each covers a set
// of pixel centres; the sets must partition the screen: no pixel twice, none left out.
void expect_every_pixel_once(int width, int height, int nx, int ny, float margin, float jitter,
                             FillRule fill_rule) {
    std::vector<Vec2> grid;
    Rng rng(3, 3);
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            bool border = i == 0 || j == 0 || i == nx || j == ny;
            Vec2 offset = border ? Vec2(0.0f)
                                 : Vec2(rng.next_float() - 0.5f, rng.next_float() - 0.5f) * jitter;
            grid.push_back(Vec2(-margin + 2.0f * margin * float(i) / float(nx),
                                -margin + 2.0f * margin * float(j) / float(ny)) +
                           offset);
        }
    std::vector<VertexInput> vertices;
    auto add = [&](Vec2 a, Vec2 b, Vec2 c) {
        for (Vec2 p : {a, b, c}) vertices.push_back({Vec3(p, 0.5f), Vec3(0, 0, 1), Vec2(1.0f)});
    };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            Vec2 a = grid[size_t(j * (nx + 1) + i)], b = grid[size_t(j * (nx + 1) + i + 1)];
            Vec2 c = grid[size_t((j + 1) * (nx + 1) + i)],
                 d = grid[size_t((j + 1) * (nx + 1) + i + 1)];
            add(a, b, d);
            add(a, d, c);
        }
    FrameBuffer target(width, height, Color(0.0f));
    Rasterizer rasterizer(target, Rasterizer::kDefaultTileSize, fill_rule);
    std::vector<int> covered(size_t(width) * size_t(height), 0);
    const std::vector<uint32_t> one_triangle = {0, 1, 2};
    for (size_t t = 0; t < vertices.size(); t += 3) {
        const std::vector<VertexInput> corners(vertices.begin() + long(t),
                                               vertices.begin() + long(t) + 3);
        target.clear(Color(0.0f));
        rasterizer.draw(PassThroughShader{}, DrawMesh{&corners, &one_triangle}, CullMode::kNone);
        rasterizer.finish();
        for (size_t p = 0; p < covered.size(); ++p) covered[p] += target.color.pixels[p].x > 0.0f;
    }
    for (size_t p = 0; p < covered.size(); ++p)
        ASSERT_EQ(covered[p], 1) << "pixel " << p % size_t(width) << ", " << p / size_t(width);
}

TEST(Rasterizer, SharedEdgesWriteEveryPixelExactlyOnce) {
    for (FillRule rule : {FillRule::kTopLeft, FillRule::kBottomLeft}) {
        // Cells of 4 × 4 pixels: every edge runs through pixel centres, the hard case that only
        // the fill rule decides.
        expect_every_pixel_once(96, 64, 24, 16, 1.0f, 0.0f, rule);
        // Jittered vertices, past the screen's edges.
        expect_every_pixel_once(97, 61, 23, 23, 1.1f, 0.04f, rule);
        // Past the guard band (±4): edges the two triangles beside them walk in opposite
        // directions are clipped, and must be cut at one point.
        expect_every_pixel_once(97, 61, 9, 7, 11.0f, 0.9f, rule);
    }
}

// A rectangle whose horizontal edges run through pixel centres (rows 2½ and 5½ of 8) and whose
// vertical ones do not: Direct3D's rule draws rows 2–4 (the top edge's centres, not the
// bottom's), GL's (Mesa's) rows 3–5. Columns 1–5 either way.
TEST(Rasterizer, TheFillRuleGivesHorizontalEdgesToTheTopOrTheBottom) {
    const float top = 1.0f - 2.0f * 2.5f / 8.0f, bottom = 1.0f - 2.0f * 5.5f / 8.0f;
    const float left = 2.0f * 1.0f / 8.0f - 1.0f, right = 2.0f * 6.0f / 8.0f - 1.0f;
    std::vector<VertexInput> corners;
    for (Vec2 p : {Vec2(left, top), Vec2(right, top), Vec2(right, bottom), Vec2(left, bottom)})
        corners.push_back({Vec3(p, 0.5f), Vec3(0, 0, 1), Vec2(1.0f)});
    const std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
    for (auto [rule, first_row] : {std::pair{FillRule::kTopLeft, 2}, {FillRule::kBottomLeft, 3}}) {
        FrameBuffer target(8, 8, Color(0.0f));
        Rasterizer rasterizer(target, Rasterizer::kDefaultTileSize, rule);
        rasterizer.draw(PassThroughShader{}, DrawMesh{&corners, &indices}, CullMode::kNone);
        rasterizer.finish();
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                EXPECT_EQ(target.color.pixels[size_t(y * 8 + x)].x,
                          y >= first_row && y < first_row + 3 && x >= 1 && x <= 5 ? 1.0f : 0.0f)
                    << "rule " << int(rule) << ", pixel " << x << ", " << y;
    }
}

// Varies per vertex so that a corner read from the wrong cache entry changes the image.
struct PositionShader {
    static constexpr int kVaryings = 2;
    ClipVertex vertex(const VertexInput& in) const {
        return {Vec4(in.position, 1.0f), {{in.uv.x, in.uv.y}}};
    }
    Color pixel(const Fragment& f) const { return Color(f.varyings.v[0], f.varyings.v[1], 0.0f); }
};

Image draw_triangles(const std::vector<VertexInput>& vertices,
                     const std::vector<uint32_t>& indices) {
    FrameBuffer target(32, 32, Color(0.0f));
    Rasterizer rasterizer(target);
    rasterizer.draw(PositionShader{}, DrawMesh{&vertices, &indices}, CullMode::kNone);
    rasterizer.finish();
    return target.color;
}

TEST(Rasterizer, CornersSharingAPostTransformCacheEntryKeepTheirOwnVertices) {
    const VertexInput a{Vec3(-0.9f, -0.9f, 0.5f), Vec3(0, 0, 1), Vec2(1, 0)},
        b{Vec3(0.9f, -0.9f, 0.5f), Vec3(0, 0, 1), Vec2(0, 1)},
        c{Vec3(0.0f, 0.9f, 0.5f), Vec3(0, 0, 1), Vec2(0.5f, 0.5f)};
    Image packed = draw_triangles({a, b, c}, {0, 1, 2, 2, 1, 0});
    // The same triangle with its corners 256 and 512 vertices apart: the indices collide in a
    // direct-mapped cache of any power-of-two size up to 256.
    std::vector<VertexInput> spread(513, VertexInput{Vec3(0.0f), Vec3(0, 0, 1), Vec2(0.0f)});
    spread[0] = a;
    spread[256] = b;
    spread[512] = c;
    Image collided = draw_triangles(spread, {0, 256, 512, 512, 256, 0});
    ASSERT_GT(std::count_if(packed.pixels.begin(), packed.pixels.end(),
                            [](const Color& p) { return p.x > 0.0f; }),
              200);
    EXPECT_EQ(0, std::memcmp(packed.pixels.data(), collided.pixels.data(),
                             packed.pixels.size() * sizeof(Color)));
}

// The raster depth shader and the ray tracer's depth integrator see the same distances, also
// for a floor that reaches behind the camera (its triangles are clipped at the near plane).
TEST(RasterScene, NearPlaneClippingAndDepthMatchTheRayTracer) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 64, "height": 48, "filter": "point"},
        "camera": {"eye": [0, 1, 0], "look_at": [0, 0.2, -3], "fov": 70, "near": 0.05, "far": 100},
        "objects": [{"type": "polygon", "vertices": [[-20, 0, 20], [20, 0, 20], [20, 0, -20], [-20, 0, -20]]},
                    {"type": "sphere", "center": [0.5, 0.5, -3], "radius": 0.5}]})");
    scene.settings.method = Method::kDepth;
    Image traced = render(scene, 1, nullptr);
    scene.settings.method = Method::kRaster;
    scene.settings.shading = RasterShading::kDepth;
    Image drawn = render(scene, 1, nullptr);
    int compared = 0;
    for (size_t i = 0; i < traced.pixels.size(); ++i) {
        float a = traced.pixels[i].x, b = drawn.pixels[i].x;
        if (a == 0.0f) {
            EXPECT_EQ(b, 0.0f);
            continue;
        }
        // The sphere is tessellated for the rasterizer: its depth differs by up to the chord sag.
        EXPECT_NEAR(a, b, 0.01f * a) << i;
        ++compared;
    }
    EXPECT_GT(compared, 1500);
}

// Under an orthographic camera w is 1 everywhere, so 1/w cannot order fragments: the depth test
// takes z (DepthKey). Two spheres that pass through each other, the first in the scene farther at
// the overlap: the normals drawn are the ray tracer's (they were the first sphere's, by draw
// order, wherever both covered a pixel).
TEST(RasterScene, OrthographicDepthTestKeepsTheNearerSurface) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 64, "height": 64, "filter": "point"},
        "camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "projection": "orthographic",
                   "ortho_height": 4, "near": 0.1, "far": 20},
        "objects": [{"type": "sphere", "center": [-0.25, 0, 0], "radius": 1},
                    {"type": "sphere", "center": [0.5, 0.1, 0.2], "radius": 1}]})");
    scene.settings.method = Method::kNormals;
    const Image traced = render(scene, 1, nullptr);
    scene.settings.method = Method::kRaster;
    scene.settings.shading = RasterShading::kNormals;
    const Image drawn = render(scene, 1, nullptr);
    int hits = 0, agree = 0;
    for (size_t i = 0; i < traced.pixels.size(); ++i) {
        if (traced.pixels[i] == Color(0.0f)) continue;
        ++hits;
        agree += glm::dot(traced.pixels[i], drawn.pixels[i]) > 0.97f;
    }
    EXPECT_GT(hits, 1000);
    // Tessellated spheres: a few pixels along the curve where they meet may go either way.
    EXPECT_GE(agree, hits - 40);
}

TEST(RasterScene, TextureCoordinatesArePerspectiveCorrectAtAGrazingAngle) {
    // A long floor quad with uv = its (x, z) mapped to [0, 1]², seen nearly edge-on: the
    // interpolated uv at each pixel must equal the uv of the point the pixel's ray hits.
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 64, "height": 32, "integrator": "raster", "shading": "uv"},
        "camera": {"eye": [0.5, 0.3, 1.2], "look_at": [0.5, 0, -6], "fov": 30, "near": 0.01, "far": 100}})");
    TriangleMesh floor;
    floor.positions = {Vec3(-20, 0, 0), Vec3(20, 0, 0), Vec3(20, 0, -40), Vec3(-20, 0, -40)};
    floor.uvs = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
    floor.indices = {0, 1, 2, 0, 2, 3};
    scene.meshes.push_back(floor);
    Instance inst;
    scene.instances.push_back(inst);
    Image image = render(scene, 1, nullptr);
    CameraRays rays(scene.camera, 64, 32);
    int checked = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            Ray r = rays.generate(Vec2(x + 0.5f, y + 0.5f));
            if (r.direction.y >= 0.0f) continue;
            Vec3 p = r.at(-r.origin.y / r.direction.y);
            if (std::fabs(p.x) > 19.9f || p.z > -0.01f || p.z < -39.0f) continue;
            EXPECT_NEAR(image.at(x, y).x, (p.x + 20.0f) / 40.0f, 2e-3f) << x << "," << y;
            EXPECT_NEAR(image.at(x, y).y, -p.z / 40.0f, 2e-3f) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 300);
}

const char* kLitQuad = R"({
    "render": {"width": 48, "height": 48, "integrator": "raster"},
    "camera": {"eye": [0, 2.5, 0.001], "look_at": [0, 0, 0], "fov": 60, "near": 0.1, "far": 10},
    "ambient": [0.05, 0.05, 0.05],
    "materials": {"m": {"base_color": [0.7, 0.5, 0.3], "specular": [0.4, 0.4, 0.4], "shininess": 20}},
    "lights": [{"type": "point", "position": [0.2, 0.3, -0.1], "intensity": 0.4, "attenuation": [0.5, 0.2, 1]}],
    "objects": [{"type": "polygon", "material": "m", "vertices": [[-1, 0, 1], [1, 0, 1], [1, 0, -1], [-1, 0, -1]]}]})";

TEST(RasterScene, PerPixelLightingOfAFlatQuadMatchesTheClosedForm) {
    test::SceneJob scene = test::scene_from_json(kLitQuad);
    scene.settings.shading = RasterShading::kPhong;
    Image image = render(scene, 1, nullptr);
    CameraRays rays(scene.camera, 48, 48);
    const Vec3 light(0.2f, 0.3f, -0.1f), eye(0, 2.5f, 0.001f), n(0, 1, 0);
    int checked = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            Ray r = rays.generate(Vec2(x + 0.5f, y + 0.5f));
            Vec3 p = r.at(-r.origin.y / r.direction.y);
            if (std::fabs(p.x) > 0.98f || std::fabs(p.z) > 0.98f) continue;
            // Evaluated independently, in double precision.
            glm::dvec3 to_light = glm::dvec3(light) - glm::dvec3(p);
            double d = glm::length(to_light);
            glm::dvec3 l = to_light / d, v = glm::normalize(glm::dvec3(eye) - glm::dvec3(p));
            double att = 1.0 / (0.5 + 0.2 * d + d * d);
            double spec = std::pow(std::max(0.0, glm::normalize(l + v).y), 20.0);
            glm::dvec3 base(0.7, 0.5, 0.3);
            glm::dvec3 expected = base * 0.05 + att * 0.4 * (base * l.y + 0.4 * spec);
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(image.at(x, y)[c], expected[c], 2e-4) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 800);
}

TEST(RasterScene, GouraudMatchesPerPixelAtVerticesAndDiffersInsideNearALight) {
    test::SceneJob scene = test::scene_from_json(kLitQuad);
    scene.settings.shading = RasterShading::kPhong;
    Image phong = render(scene, 1, nullptr);
    scene.settings.shading = RasterShading::kGouraud;
    Image gouraud = render(scene, 1, nullptr);
    // Pixel nearest the quad's corner (−1, 0, 1) seen from above, and the centre under the light.
    CameraRays rays(scene.camera, 48, 48);
    auto pixel_of = [&](Vec3 world) {
        Mat4 clip = scene.camera.clip_from_view(1.0f) * scene.camera.view_from_world();
        Vec4 c = clip * Vec4(world, 1.0f);
        return glm::ivec2(int((c.x / c.w * 0.5f + 0.5f) * 48), int((0.5f - c.y / c.w * 0.5f) * 48));
    };
    glm::ivec2 corner = pixel_of(Vec3(-0.99f, 0, 0.99f)), centre = pixel_of(Vec3(0.2f, 0, -0.1f));
    EXPECT_NEAR(gouraud.at(corner.x, corner.y).x, phong.at(corner.x, corner.y).x, 0.01f);
    // Four vertices far from a close light cannot reproduce its bright spot.
    EXPECT_GT(phong.at(centre.x, centre.y).x, gouraud.at(centre.x, centre.y).x + 0.05f);
}

TEST(RasterScene, PerPixelRasterAgreesWithRaycastOnADiffuseScene) {
    test::SceneJob scene = test::scene_from_json(R"({
        "render": {"width": 80, "height": 60, "filter": "point"},
        "camera": {"eye": [0, 1, 4], "look_at": [0, 0.5, 0], "fov": 45, "near": 0.1, "far": 50},
        "lights": [{"type": "point", "position": [1, 3, 3], "intensity": 6}],
        "objects": [{"type": "polygon", "vertices": [[-2, 0, 2], [2, 0, 2], [2, 0, -2], [-2, 0, -2]],
                     "material": {"base_color": [0.6, 0.6, 0.6]}},
                    {"type": "box", "min": [-0.3, 0, -0.3], "max": [0.3, 0.6, 0.3], "material": {"base_color": [0.2, 0.5, 0.8]}}]})");
    scene.settings.method = Method::kRaycast;
    Image traced = render(scene, 1, nullptr);
    scene.settings.method = Method::kRaster;
    scene.settings.shading = RasterShading::kPhong;
    Image drawn = render(scene, 1, nullptr);
    size_t agree = 0, lit = 0;
    for (size_t i = 0; i < traced.pixels.size(); ++i) {
        // The box shadows the floor behind it in the ray tracer only; compare where both are lit.
        bool shadowed = traced.pixels[i].x == 0.0f && drawn.pixels[i].x > 0.0f;
        if (shadowed) continue;
        ++lit;
        bool same = true;
        for (int c = 0; c < 3; ++c)
            same = same && std::fabs(std::min(1.0f, traced.pixels[i][c]) -
                                     std::min(1.0f, drawn.pixels[i][c])) <= 1.0f / 255.0f;
        agree += same;
    }
    EXPECT_GE(double(agree), 0.995 * double(lit));
}

TEST(RasterScene, OutputIsIdenticalForOneAndTwoThreads) {
    Diagnostics diagnostics;
    test::SceneJob scene = test::scene_from_json(kLitQuad);
    scene.settings.width = 200;
    scene.settings.height = 150;
    Image one = render(scene, 1, nullptr), two = render(scene, 2, nullptr);
    EXPECT_EQ(0,
              std::memcmp(one.pixels.data(), two.pixels.data(), one.pixels.size() * sizeof(Color)));
}

// Two-sided lighting as OpenGL does it: the triangle's winding on screen picks the side, not
// the vertex normals. A front-facing triangle whose normals lean away from the viewer, towards
// a light behind it, is lit. Seen from the light's side, it shows its back face, lit with the
// reversed normals, which point away from the light: dark, although the vertex normals face
// this viewer and the light.
TEST(RasterScene, TwoSidedLightingPicksTheSideByWinding) {
    for (RasterShading shading : {RasterShading::kPhong, RasterShading::kGouraud}) {
        SCOPED_TRACE(name_of(kRasterShadingNames, shading));
        test::SceneJob scene = test::scene_from_json(R"({
            "render": {"width": 32, "height": 32, "integrator": "raster"},
            "camera": {"eye": [0, 0, 3], "look_at": [0, 0, 0], "fov": 60, "near": 0.1, "far": 10},
            "lights": [{"type": "point", "position": [0, 0, -2], "intensity": 4}]})");
        scene.settings.shading = shading;
        TriangleMesh triangle;
        triangle.positions = {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(0, 1, 0)};  // faces +z
        Vec3 away = glm::normalize(Vec3(0.2f, 0.0f, -1.0f));
        triangle.normals = {away, away, away};
        triangle.indices = {0, 1, 2};
        scene.meshes.push_back(triangle);
        scene.instances.push_back(Instance{});
        Image front = render(scene, 1, nullptr);
        EXPECT_GT(front.at(16, 18).x, 0.2f);
        scene.camera = Camera::look_at(Vec3(0, 0, -3), Vec3(0.0f), Vec3(0, 1, 0), 60.0f);
        Image back = render(scene, 1, nullptr);
        EXPECT_EQ(back.at(16, 18).x, 0.0f);
    }
}

// A renderer kept between frames (its buffers and prepared geometry reused) draws each frame as
// a fresh one would, whatever it drew before.
TEST(RasterScene, FramesOfAKeptRendererEqualFreshRenders) {
    test::SceneJob scene = test::scene_from_json(kLitQuad);
    Camera elsewhere = Camera::look_at(Vec3(2, 1, 2), Vec3(0.0f), Vec3(0, 1, 0), 50.0f);
    RasterRenderer renderer(scene, scene.settings.raster());
    renderer.render(elsewhere, RasterShading::kPhong);
    renderer.render(scene.camera, RasterShading::kNormals);
    Image kept = renderer.render(scene.camera, RasterShading::kPhong);
    Image fresh = render_raster(scene, scene.settings.raster(), RasterShading::kPhong);
    EXPECT_EQ(0, std::memcmp(kept.pixels.data(), fresh.pixels.data(),
                             kept.pixels.size() * sizeof(Color)));
    EXPECT_EQ(kept.content, ImageContent::kRadiance);
}

TEST(RasterScene, UnknownShadingIsAnError) {
    std::string error =
        test::input_error_of([] { test::scene_from_json(R"({"render": {"shading": "toon"}})"); });
    EXPECT_NE(error.find("test.json:/render/shading: unknown shading 'toon' (available: phong, "),
              std::string::npos)
        << error;
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// Two triangles sharing an edge that the near plane or the guard band cuts walk it in opposite
// directions; both must cut it at the same point, or a sliver between them opens on screen. The
// same triangle wound the other way round must therefore clip to the same corners.
TEST(TriangleSetup, ClippingCutsAnEdgeAtTheSamePointWalkedEitherWay) {
    Camera camera;
    camera.vertical_fov_degrees = 60.0f;
    camera.near_clip = 0.1f;
    camera.far_clip = 100.0f;
    const Mat4 clip_from_view = camera.clip_from_view(1.0f);
    Rng rng(5, 5);
    auto u = [&] { return rng.next_float() - 0.5f; };
    auto corners = [](const ClipVertex* polygon, int n) {
        std::set<std::array<float, 4>> out;
        for (int i = 0; i < n; ++i) {
            const Vec4& p = polygon[i].position;
            out.insert({p.x, p.y, p.z, p.w});
        }
        return out;
    };
    int cut = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        // Corners before and behind the near plane and far outside the guard band.
        ClipVertex tri[3];
        for (ClipVertex& v : tri)
            v.position = clip_from_view *
                         Vec4(20.0f * u(), 20.0f * u(), 0.5f - 3.0f * rng.next_float(), 1.0f);
        ClipVertex forward[kMaxClippedPolygon] = {tri[0], tri[1], tri[2]};
        ClipVertex backward[kMaxClippedPolygon] = {tri[0], tri[2], tri[1]};
        const int n = clip_polygon(forward, 3, 0), m = clip_polygon(backward, 3, 0);
        ASSERT_EQ(n, m) << "trial " << trial;
        ASSERT_TRUE(corners(forward, n) == corners(backward, m)) << "trial " << trial;
        cut += n > 3;
    }
    EXPECT_GT(cut, 5000);  // most triangles were cut
}

}  // namespace
}  // namespace glint
