#pragma once

#include "core/rng.h"
#include "scene/scene.h"

namespace glint::test {

// A random camera in a generated level (visibility/level_generator.h) of one of five kinds:
// inside a room (0), in a doorway on its plane (1) or just off it (2), outdoors looking at the
// building (3), behind the block of buildings looking through them (4).
inline Camera random_level_camera(const Scene& scene, Rng& rng, int kind) {
    const VisibilityLevel& level = scene.level;
    auto u = [&] { return rng.next_float(); };
    Vec3 eye, target;
    if (kind == 0) {  // inside a room
        const Bounds3& box =
            level.zones[size_t(rng.next_u32() % (level.zones.size() - 1))].boxes[0];
        eye = glm::mix(box.min + Vec3(0.3f), box.max - Vec3(0.3f), Vec3(u(), u(), u()));
        target = eye + Vec3(u() - 0.5f, 0.6f * (u() - 0.5f), u() - 0.5f);
    } else if (kind == 1 || kind == 2) {  // in a doorway: on its plane (1), or just off it (2)
        const Portal& p = level.portals[rng.next_u32() % level.portals.size()];
        Vec3 centre(0.0f);
        for (Vec3 v : p.vertices) centre += v / float(p.vertices.size());
        Vec3 normal = glm::normalize(
            glm::cross(p.vertices[1] - p.vertices[0], p.vertices[2] - p.vertices[0]));
        float off = kind == 1 ? 0.0f : (u() - 0.5f) * 0.05f;
        eye = centre + off * normal +
              0.3f * Vec3(u() - 0.5f, u() - 0.5f, u() - 0.5f) * (Vec3(1.0f) - glm::abs(normal));
        target = eye + (u() < 0.5f ? 1.0f : -1.0f) * normal +
                 0.8f * Vec3(u() - 0.5f, 0.3f * (u() - 0.5f), u() - 0.5f);
    } else if (kind == 3) {  // outdoors, looking at the building
        eye = Vec3(-30.0f + 60.0f * u(), 1.0f + 10.0f * u(), -20.0f - 20.0f * u());
        target = Vec3(10.0f * u(), 2.0f, 5.0f * u());
    } else {  // behind the block of buildings, looking through them
        eye = Vec3(-30.0f + 70.0f * u(), 1.0f + 5.0f * u(), -75.0f - 10.0f * u());
        target = Vec3(10.0f * u(), 3.0f, 0.0f);
    }
    if (glm::length(target - eye) < 1e-3f) target = eye + Vec3(1, 0, 0);
    Camera camera = Camera::look_at(eye, target, Vec3(0, 1, 0), 40.0f + 50.0f * u());
    camera.near_clip = 0.01f;
    camera.far_clip = 1000.0f;
    return camera;
}

}  // namespace glint::test
