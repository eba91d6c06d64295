#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/rng.h"
#include "raster/raster_renderer.h"
#include "support/level_cameras.h"
#include "support/surface_agreement.h"
#include "support/test_support.h"
#include "visibility/level_generator.h"

// Where separate meshes meet, the rasterizer leaves no pixel uncovered and shows no face that
// is hidden: abutting boxes placed by different transforms, at random sub-pixel offsets and
// scales and far from the origin, cover every pixel centre inside their union exactly once;
// and generated levels show, pixel for pixel, the surfaces the ray tracer sees at the same
// pixel centres, except where an edge runs through a centre.

namespace glint {
namespace {

constexpr Vec3 kFront(0.0f, 0.0f, -1.0f);  // the wall's face towards the camera

// A wall of ny rows of nx boxes that abut, each placed its own way, its front faces in the plane
// z = origin.z; cell sides and the origin are chosen so that every corner is a float.
struct BoxWall {
    Scene scene;
    Vec3 lo, hi;  // the union's front rectangle (z = lo.z = hi.z)
};

// How each box of the wall reaches world space.
enum class Placement { kWorldBox, kUnitBoxScaled, kCentredBox, kMirrored, kRotated, kMesh, kCount };

uint32_t add_unit_cube_mesh(Scene& scene) {
    TriangleMesh mesh;
    mesh.name = "cube";
    for (int i = 0; i < 8; ++i)
        mesh.positions.push_back(Vec3(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)));
    // Two counter-clockwise triangles per face, seen from outside.
    const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces)
        mesh.indices.insert(mesh.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
    scene.meshes.push_back(std::move(mesh));
    return uint32_t(scene.meshes.size() - 1);
}

BoxWall make_box_wall(Rng& rng, float unit, Vec3 origin, int nx, int ny) {
    BoxWall wall;
    Scene& scene = wall.scene;
    scene.materials.emplace_back();
    const uint32_t cube = add_unit_cube_mesh(scene);
    // n cells over `steps` quarters of a unit, cut at distinct random quarters.
    auto cuts = [&](int n, int steps) {
        std::vector<int> at{0, steps};
        while (int(at.size()) < n + 1) {
            int c = 1 + int(rng.next_u32() % uint32_t(steps - 1));
            if (std::find(at.begin(), at.end(), c) == at.end()) at.push_back(c);
        }
        std::sort(at.begin(), at.end());
        std::vector<float> out;
        for (int c : at) out.push_back(unit * float(c) / 4.0f);
        return out;
    };
    const int width_steps = 4 * nx + int(rng.next_u32() % 16);
    const std::vector<float> ys = cuts(ny, 4 * ny + int(rng.next_u32() % 16));
    // Every row cut its own way, as bricks are laid: a corner of one row lies inside an edge of
    // the row beside it (T-junctions), and the rows still end flush.
    for (int j = 0; j < ny; ++j) {
        const std::vector<float> xs = cuts(nx, width_steps);
        for (int i = 0; i < nx; ++i) {
            const float depth = unit * float(1 + rng.next_u32() % 4) / 2.0f;
            const Vec3 min = origin + Vec3(xs[size_t(i)], ys[size_t(j)], 0.0f);
            const Vec3 max = origin + Vec3(xs[size_t(i) + 1], ys[size_t(j) + 1], depth);
            const Vec3 centre = 0.5f * (min + max), half = 0.5f * (max - min);
            Instance inst;
            inst.kind = ShapeKind::kBox;
            inst.shape = uint32_t(scene.boxes.size());
            Box box{Vec3(-1.0f), Vec3(1.0f)};
            switch (Placement(rng.next_u32() % uint32_t(Placement::kCount))) {
                case Placement::kWorldBox:
                    box = {min, max};
                    break;
                case Placement::kUnitBoxScaled:
                    box = {Vec3(0.0f), Vec3(1.0f)};
                    inst.world_from_object =
                        Transform::translate(min) * Transform::scale(max - min);
                    break;
                case Placement::kCentredBox:
                    inst.world_from_object = Transform::translate(centre) * Transform::scale(half);
                    break;
                case Placement::kMirrored:
                    inst.world_from_object = Transform::translate(centre) *
                                             Transform::scale(Vec3(-half.x, half.y, half.z));
                    break;
                case Placement::kRotated:  // a quarter turn about the wall's normal
                    inst.world_from_object = Transform::translate(centre) *
                                             Transform::rotate(90.0f, Vec3(0, 0, 1)) *
                                             Transform::scale(Vec3(half.y, half.x, half.z));
                    break;
                default:
                    inst.kind = ShapeKind::kMesh;
                    inst.shape = cube;
                    inst.world_from_object =
                        Transform::translate(min) * Transform::scale(max - min);
                    break;
            }
            if (inst.kind == ShapeKind::kBox) scene.boxes.push_back(box);
            scene.instances.push_back(inst);
        }
    }
    wall.lo = origin;
    wall.hi = origin + Vec3(unit * float(width_steps) / 4.0f, ys.back(), 0.0f);
    return wall;
}

// Whether the ray through pixel position p (in pixels, y down) meets the wall's front rectangle,
// in double precision.
bool ray_meets_front(const BoxWall& wall, const glm::dmat4& world_from_clip, glm::dvec2 p,
                     int width, int height) {
    const glm::dvec2 ndc(2.0 * p.x / width - 1.0, 1.0 - 2.0 * p.y / height);
    glm::dvec4 near = world_from_clip * glm::dvec4(ndc, -1.0, 1.0);
    glm::dvec4 far = world_from_clip * glm::dvec4(ndc, 1.0, 1.0);
    const glm::dvec3 a = glm::dvec3(near) / near.w, b = glm::dvec3(far) / far.w;
    const double t = (double(wall.lo.z) - a.z) / (b.z - a.z);
    if (!(t >= 0.0 && t <= 1.0)) return false;
    const glm::dvec3 q = a + t * (b - a);
    return q.x > wall.lo.x && q.x < wall.hi.x && q.y > wall.lo.y && q.y < wall.hi.y;
}

bool is_front(Color normal) { return max_component(glm::abs(normal - kFront)) < 1e-3f; }

TEST(RasterSeams, AbuttingBoxesCoverEveryPixelCentreInsideTheirUnionExactlyOnce) {
    constexpr int kWidth = 64, kHeight = 48;
    // The snapped edges sit within 1/512 pixel of the true ones: centres nearer than this (in
    // pixels) to the union's outline may go either way.
    constexpr double kOutlineMargin = 0.01;
    const float origins[] = {0.0f, 1000.0f, 100000.0f};
    Rng rng(20, 1);
    int checked_inside = 0;
    for (int trial = 0; trial < 36; ++trial) {
        const float unit = std::ldexp(1.0f, int(rng.next_u32() % 9) - 4);  // 1/16 … 16
        const float far = origins[trial % 3];
        const Vec3 origin = Vec3(far, -far, far) + unit * Vec3(float(rng.next_u32() % 64),
                                                               float(rng.next_u32() % 64), 0.0f);
        const BoxWall wall = make_box_wall(rng, unit, origin, 4, 3);
        const Vec3 size = wall.hi - wall.lo;
        // From nearly touching (the wall reaches past the guard band) to seeing it whole.
        const float distance = glm::length(size) * (0.1f + 2.0f * rng.next_float());
        const Vec3 target = wall.lo + size * Vec3(rng.next_float(), rng.next_float(), 0.0f);
        const Vec3 eye = target + distance * glm::normalize(Vec3(rng.next_float() - 0.5f,
                                                                 rng.next_float() - 0.5f, -1.0f));
        Camera camera =
            Camera::look_at(eye, target, Vec3(0, 1, 0), 30.0f + 40.0f * rng.next_float());
        camera.near_clip = distance * 0.01f;
        camera.far_clip = distance * 100.0f;
        const std::string where = "trial " + std::to_string(trial) + ", unit " +
                                  std::to_string(unit) + ", origin " + std::to_string(far);

        RasterSettings settings;
        settings.width = kWidth;
        settings.height = kHeight;
        RasterRenderer renderer(wall.scene, settings);
        // Each box alone: which pixel centres its front face covers.
        std::vector<int> covered(size_t(kWidth * kHeight), 0);
        const size_t boxes = wall.scene.instances.size();
        for (size_t b = 0; b < boxes; ++b) {
            std::vector<uint8_t> draw(boxes, 0);
            draw[b] = 1;
            const Image& image = renderer.render(camera, RasterShading::kNormals, &draw);
            for (size_t p = 0; p < covered.size(); ++p) covered[p] += is_front(image.pixels[p]);
        }
        const Image& together = renderer.render(camera, RasterShading::kNormals);
        const glm::dmat4 world_from_clip =
            glm::dmat4(camera.world_from_view) *
            glm::inverse(glm::dmat4(camera.clip_from_view(float(kWidth) / float(kHeight))));
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                // Inside or outside the union even a margin away in every direction; otherwise
                // the centre lies on its outline, where either answer is right.
                int meets = 0;
                const glm::dvec2 c(x + 0.5, y + 0.5);
                for (glm::dvec2 d :
                     {glm::dvec2(0.0), glm::dvec2(kOutlineMargin, 0.0),
                      glm::dvec2(-kOutlineMargin, 0.0), glm::dvec2(0.0, kOutlineMargin),
                      glm::dvec2(0.0, -kOutlineMargin)})
                    meets += ray_meets_front(wall, world_from_clip, c + d, kWidth, kHeight);
                if (meets != 0 && meets != 5) continue;
                const size_t p = size_t(y * kWidth + x);
                ASSERT_EQ(covered[p], meets ? 1 : 0) << where << ", pixel " << x << ", " << y;
                if (meets) {
                    ++checked_inside;
                    ASSERT_TRUE(is_front(together.pixels[p]))
                        << where << ", pixel " << x << ", " << y << " shows a hidden face";
                }
            }
    }
    EXPECT_GT(checked_inside, 36 * kWidth * kHeight / 4);  // the walls fill much of the frames
}

test::SceneJob level(int rooms, uint64_t seed, int width, int height) {
    nlohmann::ordered_json json = generate_level(rooms, seed);
    json["render"]["width"] = width;
    json["render"]["height"] = height;
    return test::scene_from_json(json.dump());
}

TEST(RasterSeams, AGeneratedLevelShowsTheSurfacesTheRayTracerSees) {
    // The reported view: 66 pixels down a wall seam showed a side face.
    test::SceneJob scene = level(30, 4, 480, 270);
    RasterRenderer renderer(scene, scene.settings.raster());
    const test::SurfaceAgreement reported =
        test::RasterSurfaceCheck(scene).compare(renderer, scene.camera, 480, 270);
    EXPECT_EQ(reported.wrong, 0) << reported.first_wrong;
    EXPECT_LT(reported.edge, 30);
}

TEST(RasterSeams, GeneratedLevelsShowTheSurfacesTheRayTracerSeesFromRandomCameras) {
    for (auto [rooms, seed] : {std::pair{10, 9ull}, std::pair{40, 7ull}}) {
        test::SceneJob scene = level(rooms, seed, 160, 90);
        RasterRenderer renderer(scene, scene.settings.raster());
        const test::RasterSurfaceCheck check(scene);
        Rng rng(seed, 11);
        test::SurfaceAgreement total;
        for (int i = 0; i < 40; ++i) {
            const Camera camera = test::random_level_camera(scene, rng, i % 5);
            const test::SurfaceAgreement one = check.compare(renderer, camera, 160, 90);
            ASSERT_EQ(one.wrong, 0)
                << rooms << " rooms, camera " << i << " at " << camera.eye().x << ", "
                << camera.eye().y << ", " << camera.eye().z << ":" << one.first_wrong;
            total += one;
        }
        EXPECT_LT(total.edge, total.pixels / 500) << rooms << " rooms";
    }
}

}  // namespace
}  // namespace glint
