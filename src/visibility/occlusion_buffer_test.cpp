#include "visibility/occlusion_buffer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/rng.h"
#include "support/test_support.h"
#include "visibility/culler.h"

namespace glint {
namespace {

// A camera at the origin looking down −z, 60° vertically, 16:9.
Camera straight_ahead() {
    return Camera::look_at(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f), Vec3(0.0f, 1.0f, 0.0f), 60.0f);
}
constexpr double kAspect = 16.0 / 9.0;

// The rectangle z = −depth, x in [x0, x1], y in [y0, y1], wound to face the eye.
OccluderFace wall(double x0, double x1, double y0, double y1, double depth) {
    OccluderFace f;
    f.vertices = {DVec3(x0, y0, -depth), DVec3(x1, y0, -depth), DVec3(x1, y1, -depth),
                  DVec3(x0, y1, -depth)};
    f.shared.assign(4, 0);
    f.magnitude = depth;
    return f;
}

DBox box(DVec3 lo, DVec3 hi) { return {lo, hi}; }

TEST(OcclusionBuffer, AWallCoversTheTexelsWhollyInsideItAtItsDepth) {
    OcclusionBuffer buffer;
    buffer.begin(straight_ahead(), kAspect);
    const OccluderFace w = wall(-2, 2, -1, 1, 10);
    buffer.add_surface({&w});
    buffer.finish();
    const int width = buffer.width(), height = buffer.height();
    const float centre = buffer.depths()[size_t(height / 2) * size_t(width) + size_t(width / 2)];
    EXPECT_LE(centre, 0.1f);  // never nearer than the wall
    EXPECT_GT(centre, 0.1f * (1.0f - 1e-4f));
    EXPECT_EQ(buffer.depths()[0], 0.0f);
    // The wall spans x/z in ±0.2 of the view's ±tan(30°)·16/9 = ±1.026 (and a guard band of a
    // sixteenth): about 0.2 / (1.026 · 1.0625) of the half-width, less a texel each side.
    int covered_in_middle_row = 0;
    for (int x = 0; x < width; ++x)
        covered_in_middle_row +=
            buffer.depths()[size_t(height / 2) * size_t(width) + size_t(x)] > 0;
    const double expected = 0.2 / (std::tan(glm::radians(30.0)) * kAspect * 1.0625) * width;
    EXPECT_LE(covered_in_middle_row, int(expected));
    EXPECT_GE(covered_in_middle_row, int(expected) - 2);
}

TEST(OcclusionBuffer, HidesOnlyWhatLiesWhollyBehind) {
    OcclusionBuffer buffer;
    buffer.begin(straight_ahead(), kAspect);
    const OccluderFace w = wall(-2, 2, -1, 1, 10);
    buffer.add_surface({&w});
    buffer.finish();
    EXPECT_TRUE(buffer.hides(box({-0.5, -0.5, -12}, {0.5, 0.5, -11})));
    EXPECT_TRUE(buffer.hides(box({-1.5, -0.8, -40}, {1.5, 0.8, -20})));       // smaller, farther
    EXPECT_FALSE(buffer.hides(box({-0.5, -0.5, -9.5}, {0.5, 0.5, -9})));      // in front
    EXPECT_FALSE(buffer.hides(box({-0.5, -0.5, -10.5}, {0.5, 0.5, -9.99})));  // through it
    EXPECT_FALSE(buffer.hides(box({1.5, -0.5, -12}, {2.5, 0.5, -11})));       // past its edge
    EXPECT_FALSE(buffer.hides(box({-0.5, -0.5, -12}, {0.5, 0.5, 1})));        // behind the eye too
    // Beyond its silhouette as seen, though behind it in depth: 2.05 at 12 is x/z 0.171 < 0.2,
    // 2.05 at 10.25 is 0.2 — the box shows past the wall's edge.
    EXPECT_FALSE(buffer.hides(box({1.9, -0.5, -12}, {2.05, 0.5, -10.25})));
}

TEST(OcclusionBuffer, WallsThatShareAnEdgeCoverTheSeam) {
    // A thin box right behind the seam between two walls: hidden only when the buffer knows
    // that nothing shows between them.
    const DBox behind_seam = box({-0.01, -0.5, -12}, {0.01, 0.5, -11});
    for (bool shared : {false, true}) {
        OcclusionBuffer buffer;
        buffer.begin(straight_ahead(), kAspect);
        OccluderFace left = wall(-2, 0, -1, 1, 10), right = wall(0, 2, -1, 1, 10);
        left.shared[1] = shared;   // its edge (0, −1) → (0, 1)
        right.shared[3] = shared;  // its edge (0, 1) → (0, −1)
        buffer.add_surface({&left, &right});
        buffer.finish();
        EXPECT_EQ(buffer.hides(behind_seam), shared) << (shared ? "shared" : "not shared");
    }
}

TEST(OcclusionBuffer, WhatTheNearPlaneCutsAwayHidesNothing) {
    // A floor-like quad from behind the eye to 20 m ahead, 0.5 below: only what lies beyond
    // the near plane occludes, and what is nearer than that hides nothing.
    Camera camera = straight_ahead();
    camera.near_clip = 1.0f;
    OcclusionBuffer buffer;
    buffer.begin(camera, kAspect);
    OccluderFace floor;
    floor.vertices = {DVec3(-5, -0.5, 5), DVec3(5, -0.5, 5), DVec3(5, -0.5, -20),
                      DVec3(-5, -0.5, -20)};
    floor.shared.assign(4, 0);
    floor.magnitude = 20.0;
    buffer.add_surface({&floor});
    buffer.finish();
    EXPECT_TRUE(buffer.hides(box({-0.2, -0.9, -8}, {0.2, -0.6, -6})));       // under it, ahead
    EXPECT_FALSE(buffer.hides(box({-0.2, -0.9, -0.5}, {0.2, -0.6, -0.2})));  // nearer than near
}

// The oracle: rooms of abutting wall boxes (the seams the buffer must close), random cameras.
// Every object the depth stage culls is, at every point of it within the view, behind an
// object that the frame draws — by rays cast in double against the boxes themselves.
bool ray_hits_box(DVec3 origin, DVec3 direction, const Bounds3& b, double& distance) {
    double t0 = 0.0, t1 = INFINITY;
    for (int a = 0; a < 3; ++a) {
        const double inv = 1.0 / direction[a];
        double ta = (double(b.min[a]) - origin[a]) * inv, tb = (double(b.max[a]) - origin[a]) * inv;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    distance = t0;
    return t0 <= t1;
}

std::string rooms_of_walls(Rng& rng) {
    std::string objects;
    auto add = [&](double x0, double y0, double z0, double x1, double y1, double z1) {
        if (!objects.empty()) objects += ",";
        objects += "{\"type\":\"box\",\"min\":[" + std::to_string(x0) + "," + std::to_string(y0) +
                   "," + std::to_string(z0) + "],\"max\":[" + std::to_string(x1) + "," +
                   std::to_string(y1) + "," + std::to_string(z1) + "]}";
    };
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {  // wall segments 4 m long that meet end to end
            const double x = 4.0 * i - 8.0, z = 4.0 * j - 8.0;
            if (rng.next_float() < 0.8f) add(x, 0, z - 0.1, x + 4, 3, z + 0.1);
            if (rng.next_float() < 0.8f) add(x - 0.1, 0, z, x + 0.1, 3, z + 4);
            // Something in each cell to hide: a crate.
            const double cx = x + 1 + 2 * rng.next_float(), cz = z + 1 + 2 * rng.next_float();
            add(cx - 0.3, 0, cz - 0.3, cx + 0.3, 0.6 + rng.next_float(), cz + 0.3);
        }
    return R"({"camera": {"eye": [0, 1.5, 0], "look_at": [0, 1.5, -1]}, "objects": [)" + objects +
           "]}";
}

TEST(OcclusionBuffer, WhatItCullsIsBehindWhatIsDrawn) {
    Rng rng(11, 4);
    uint64_t culled = 0, points = 0;
    for (int level = 0; level < 6; ++level) {
        const test::SceneJob scene = test::scene_from_json(rooms_of_walls(rng));
        // Counted as many triangles each, so that the stage always pays and runs.
        const std::vector<uint32_t> triangles(scene.instances.size(), 10000);
        VisibilityCuller culler(scene, triangles);
        for (int c = 0; c < 60; ++c) {
            // Half among the walls looking anywhere, half outside them (up to 60 m away) looking
            // at them, where a texel spans more than a wall is thick.
            const float angle = 6.2831853f * rng.next_float();
            Vec3 eye(-9.0f + 18.0f * rng.next_float(), 0.2f + 2.6f * rng.next_float(),
                     -9.0f + 18.0f * rng.next_float());
            Vec3 target =
                eye + Vec3(std::cos(angle), 0.6f * rng.next_float() - 0.3f, std::sin(angle));
            if (c % 2) {
                const float distance = 12.0f + 48.0f * rng.next_float();
                eye = Vec3(distance * std::cos(angle), 0.5f + 6.0f * rng.next_float(),
                           distance * std::sin(angle));
                target = Vec3(8.0f * rng.next_float() - 4.0f, 1.0f, 8.0f * rng.next_float() - 4.0f);
            }
            const Camera camera = Camera::look_at(eye, target, Vec3(0.0f, 1.0f, 0.0f),
                                                  20.0f + 60.0f * rng.next_float());
            const std::vector<uint8_t> in_view =
                culler.cull(camera, float(kAspect), CullLevel::kFrustum);
            const std::vector<uint8_t> draw =
                culler.cull(camera, float(kAspect), CullLevel::kOccluders);
            const std::array<HalfSpace, 6> frustum = camera_frustum(camera, kAspect);
            for (size_t i = 0; i < draw.size(); ++i) {
                if (!in_view[i] || draw[i]) continue;
                ++culled;
                const Bounds3 b = scene.object_bounds(scene.instances[i]);
                for (int s = 0; s < 400; ++s) {
                    // A point on the box's surface, within the view.
                    DVec3 p(glm::mix(b.min, b.max,
                                     Vec3(rng.next_float(), rng.next_float(), rng.next_float())));
                    const int axis = s % 3;
                    p[axis] = (s / 3) % 2 ? b.max[axis] : b.min[axis];
                    const DVec3 to = p - DVec3(eye);
                    bool seen = true;
                    for (const HalfSpace& plane : frustum)
                        seen = seen && signed_distance(plane, to) >= 0;
                    if (!seen) continue;
                    ++points;
                    const double length = glm::length(to);
                    bool hidden = false;
                    for (size_t o = 0; o < draw.size() && !hidden; ++o) {
                        double t = 0.0;
                        hidden = draw[o] &&
                                 ray_hits_box(DVec3(eye), to / length,
                                              scene.object_bounds(scene.instances[o]), t) &&
                                 t < length * (1.0 - 1e-6);
                    }
                    ASSERT_TRUE(hidden) << "level " << level << ", camera " << c << ": object " << i
                                        << " shows at " << p.x << ", " << p.y << ", " << p.z;
                }
            }
        }
    }
    EXPECT_GT(culled, 200u);
    EXPECT_GT(points, 10000u);
}

}  // namespace
}  // namespace glint
