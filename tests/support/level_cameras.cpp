#include "support/level_cameras.h"

#include <algorithm>
#include <cmath>

namespace glint::test {

namespace {

// The building: every zone but the generator's last, the outdoors.
Bounds3 building_bounds(const VisibilityLevel& level) {
    Bounds3 b;
    for (size_t z = 0; z + 1 < level.zones.size(); ++z)
        for (const Bounds3& box : level.zones[z].boxes) b.grow(box);
    return b;
}

bool near_an_object(const Scene& scene, Vec3 eye, float margin) {
    for (const Instance& inst : scene.instances) {
        if (inst.kind == ShapeKind::kPlane) continue;
        const Bounds3 local = scene.object_bounds(inst);
        Bounds3 world;
        for (int i = 0; i < 8; ++i) world.grow(inst.world_from_object.point(local.corner(i)));
        if (glm::all(glm::greaterThan(eye, world.min - margin)) &&
            glm::all(glm::lessThan(eye, world.max + margin)))
            return true;
    }
    return false;
}

Vec3 random_direction(Rng& rng) {
    const float z = 2.0f * rng.next_float() - 1.0f, phi = 2.0f * kPi * rng.next_float();
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return Vec3(r * std::cos(phi), z, r * std::sin(phi));
}

}  // namespace

Camera random_level_camera(const Scene& scene, Rng& rng, int kind) {
    const VisibilityLevel& level = scene.level;
    const Bounds3 building = building_bounds(level);
    const float top = building.max.y;
    auto u = [&] { return rng.next_float(); };
    auto in_building = [&] { return glm::mix(building.min, building.max, Vec3(u(), u(), u())); };
    Vec3 eye, target;
    for (int attempt = 0;; ++attempt) {
        switch (kind % kLevelCameraKinds) {
            case 0: {  // inside a room
                const Bounds3& box =
                    level.zones[size_t(rng.next_u32() % (level.zones.size() - 1))].boxes[0];
                eye = glm::mix(box.min + Vec3(0.3f), box.max - Vec3(0.3f), Vec3(u(), u(), u()));
                target = eye + random_direction(rng);
                break;
            }
            case 1:
            case 2: {  // in a doorway: on its plane (1), or just off it (2)
                const Portal& p = level.portals[rng.next_u32() % level.portals.size()];
                Vec3 centre(0.0f);
                for (Vec3 v : p.vertices) centre += v / float(p.vertices.size());
                const Vec3 normal = polygon_normal(p.vertices);
                const float off = kind % kLevelCameraKinds == 1 ? 0.0f : (u() - 0.5f) * 0.05f;
                eye = centre + off * normal +
                      0.3f * Vec3(u() - 0.5f, u() - 0.5f, u() - 0.5f) *
                          (Vec3(1.0f) - glm::abs(normal));
                target = eye + (u() < 0.5f ? 1.0f : -1.0f) * normal + 0.8f * random_direction(rng);
                break;
            }
            case 3: {  // outdoors around the building, looking at it
                const float angle = 2.0f * kPi * u(), reach = 1.0f + 30.0f * u();
                const Vec3 centre = building.center(), half = 0.5f * building.extent();
                const Vec2 dir(std::cos(angle), std::sin(angle));
                const float to_edge = std::min(half.x / std::max(1e-3f, std::fabs(dir.x)),
                                               half.z / std::max(1e-3f, std::fabs(dir.y)));
                eye = Vec3(centre.x + dir.x * (to_edge + reach), 0.3f + (top + 8.0f) * u(),
                           centre.z + dir.y * (to_edge + reach));
                target = in_building();
                break;
            }
            case 4:  // behind the block of outdoor buildings, looking through them
                eye = Vec3(-30.0f + 70.0f * u(), 1.0f + 5.0f * u(), -75.0f - 10.0f * u());
                target = in_building();
                break;
            case 5:  // above the building, looking down at it
                eye = glm::mix(building.min - Vec3(10.0f), building.max + Vec3(10.0f),
                               Vec3(u(), 0.0f, u()));
                eye.y = top + 1.0f + 30.0f * u();
                target = in_building();
                break;
            case 6:  // below the ground
                eye = glm::mix(building.min - Vec3(20.0f), building.max + Vec3(20.0f),
                               Vec3(u(), 0.0f, u()));
                eye.y = -0.7f - 5.0f * u();
                target = eye + random_direction(rng);
                break;
            default:  // anywhere outdoors, looking anywhere
                eye = glm::mix(building.min - Vec3(60.0f, 0.0f, 80.0f),
                               building.max + Vec3(60.0f, 25.0f, 60.0f), Vec3(u(), u(), u()));
                target = eye + random_direction(rng);
                break;
        }
        if (attempt < 100 && near_an_object(scene, eye, 0.03f)) continue;
        if (kind % kLevelCameraKinds == 7 && attempt < 100 &&
            glm::all(glm::greaterThan(eye, building.min)) &&
            glm::all(glm::lessThan(eye, building.max)))
            continue;  // indoors: kind 0
        break;
    }
    // look_at needs a direction not along its up vector.
    Vec3 forward = target - eye;
    if (glm::length(forward) < 1e-3f) forward = Vec3(1, 0, 0);
    forward = glm::normalize(forward);
    const Vec3 up = std::fabs(forward.y) > 0.999f ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    Camera camera = Camera::look_at(eye, eye + forward, up, 40.0f + 50.0f * u());
    camera.near_clip = 0.01f;
    camera.far_clip = 1000.0f;
    return camera;
}

Camera placed_camera(const Camera& camera, float scale, Vec3 offset) {
    Camera placed = camera;
    placed.world_from_view[3] = Vec4(camera.eye() * scale + offset, 1.0f);
    placed.near_clip *= scale;
    placed.far_clip *= scale;
    placed.ortho_height *= scale;
    return placed;
}

nlohmann::ordered_json placed_level(nlohmann::ordered_json level, float scale, Vec3 offset) {
    using Json = nlohmann::ordered_json;
    auto point = [&](Json& p) {
        for (int i = 0; i < 3; ++i) p[size_t(i)] = p[size_t(i)].get<float>() * scale + offset[i];
    };
    auto polygon = [&](Json& vertices) {
        for (Json& v : vertices) point(v);
    };
    for (Json& object : level["objects"]) {
        for (const char* key : {"min", "max", "center"})
            if (object.contains(key)) point(object[key]);
        if (object.contains("radius")) object["radius"] = object["radius"].get<float>() * scale;
    }
    point(level["camera"]["eye"]);
    point(level["camera"]["look_at"]);
    for (Json& step : level["camera_path"]) {
        point(step["eye"]);
        point(step["look_at"]);
    }
    for (Json& zone : level["zones"])
        for (Json& box : zone["boxes"]) {
            point(box["min"]);
            point(box["max"]);
        }
    for (Json& portal : level["portals"]) polygon(portal["vertices"]);
    for (Json& a : level["anti_portals"]) {
        polygon(a["vertices"]);
        if (a.contains("holes"))
            for (Json& hole : a["holes"]) polygon(hole);
    }
    if (level.contains("fog"))
        for (const char* key : {"start", "end"})
            if (level["fog"].contains(key))
                level["fog"][key] = level["fog"][key].get<float>() * scale;
    return level;
}

}  // namespace glint::test
