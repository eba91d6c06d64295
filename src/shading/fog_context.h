#pragma once

#include "scene/scene.h"
#include "shading/fog.h"

namespace glint {

// The scene's fog with the light its height fog scatters (the first directional light), and the
// camera its distance measures refer to.
struct SceneFog {
    FogContext context;
    FogView view;

    SceneFog(const Scene& scene, float aspect) : SceneFog(scene, scene.camera, aspect) {}
    SceneFog(const Scene& scene, const Camera& camera, float aspect) {
        context.settings = &scene.fog;
        for (const Light& light : scene.lights)
            if (light.type == LightType::kDirectional) {
                context.light_direction = light.direction;
                context.has_light = true;
                break;
            }
        view.eye = camera.eye();
        view.view_from_world = camera.view_from_world();
        view.clip_from_world = camera.clip_from_view(aspect) * view.view_from_world;
    }

    bool enabled() const { return context.settings->enabled(); }

    // Fog on a surface at world point p seen along a segment from `origin` (the eye for primary
    // rays) of `length` in unit `direction`. Secondary segments measure their own length (range),
    // or the plane distance; the camera-based measures only make sense from the eye.
    Color on_segment(Color surface, Vec3 p, Vec3 origin, Vec3 direction, float length,
                     bool from_eye) const {
        const FogSettings& fog = *context.settings;
        if (fog.mode != FogMode::kNone) {
            float d = from_eye || fog.distance == FogDistance::kPlane ? fog_distance(fog, view, p)
                                                                      : length;
            surface = blend_fog(surface, fog_factor(fog, d), fog.color);
        }
        return apply_height_fog(context, surface, origin, direction, length);
    }

    // Fog on the background seen along unit `direction` from `origin` (nothing is hit: infinitely
    // far).
    Color on_background(Color background, Vec3 origin, Vec3 direction) const {
        const FogSettings& fog = *context.settings;
        if (!fog.apply_to_background) return background;
        if (fog.mode != FogMode::kNone) {
            // The depth buffer's far end is 1; every other measure is infinite.
            float d = fog.distance == FogDistance::kDeviceDepth ? 1.0f : kInfinity;
            if (fog.distance == FogDistance::kPlane && glm::dot(Vec3(fog.plane), direction) == 0.0f)
                d = std::fabs(glm::dot(Vec3(fog.plane), origin) + fog.plane.w);
            background = blend_fog(background, fog_factor(fog, d), fog.color);
        }
        return apply_height_fog(context, background, origin, direction, kInfinity);
    }
};

}  // namespace glint
