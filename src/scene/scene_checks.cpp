#include "scene/scene_checks.h"

#include <fmt/core.h>

#include <cmath>
#include <string>

#include "core/error.h"

namespace glint {

namespace {

std::string describe(Vec3 v) { return fmt::format("({:g}, {:g}, {:g})", v.x, v.y, v.z); }

bool within_range(float v) { return std::isfinite(v) && std::fabs(v) <= kMaxCoordinate; }
bool within_range(Vec3 v) { return within_range(v.x) && within_range(v.y) && within_range(v.z); }

void require(bool ok, const std::string& place, const std::string& what) {
    if (!ok) throw InputError("", place, what + " is not finite or lies beyond ±1e9");
}

bool finite(const Mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

}  // namespace

void check_scene_coordinates(const Scene& scene) {
    const Camera& camera = scene.camera;
    require(finite(camera.world_from_view) && within_range(camera.eye()), "camera",
            "the eye " + describe(camera.eye()));
    for (size_t i = 0; i < scene.lights.size(); ++i)
        require(within_range(scene.lights[i].position), "light " + std::to_string(i),
                "the position " + describe(scene.lights[i].position));
    for (const Instance& inst : scene.instances) {
        const std::string place = "object '" + inst.name + "'";
        require(finite(inst.world_from_object.matrix) && finite(inst.world_from_object.inverse),
                place, "the transform");
        const Bounds3 b = inst.world_from_object.apply(scene.object_bounds(inst));
        if (!b.empty())
            require(within_range(b.min) && within_range(b.max), place,
                    "the extent " + describe(b.min) + " .. " + describe(b.max));
    }
    for (const Plane& p : scene.planes)
        require(within_range(p.point), "plane", "the point " + describe(p.point));
}

}  // namespace glint
