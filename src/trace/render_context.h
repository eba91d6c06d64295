#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "accel/accelerator.h"
#include "scene/scene.h"
#include "shading/ambient_occlusion.h"
#include "shading/area_lights.h"
#include "shading/environment_light.h"
#include "shading/fog_context.h"
#include "shading/light_sampler.h"
#include "shading/sphere_lights.h"
#include "trace/texture_footprint.h"
#include "trace/trace_settings.h"

namespace glint {

// A camera ray's cone: as wide as its pixel at one sample, narrowing as 1/√spp (down to an
// eighth) as pbrt scales its ray differentials, since the samples themselves then cover the
// pixel. Orthographic pixels keep their width; equirectangular ones span π / height.
inline RayCone camera_ray_cone(const Camera& camera, const TraceSettings& t) {
    const float samples =
        std::max(0.125f, 1.0f / std::sqrt(float(std::max(1, t.samples_per_pixel))));
    const float height = float(t.height);
    switch (camera.projection) {
        case Projection::kOrthographic:
            return {camera.ortho_height / height * samples, 0.0f};
        case Projection::kEquirectangular:
            return {0.0f, glm::pi<float>() / height * samples};
        case Projection::kPerspective:
            break;
    }
    return {0.0f,
            2.0f * std::tan(0.5f * glm::radians(camera.vertical_fov_degrees)) / height * samples};
}

// What every integrator reads while rendering one frame; built once, shared by all threads.
struct RenderContext {
    const Scene& scene;
    TraceSettings settings;
    const Accelerator& accelerator;
    std::vector<EmissiveTriangle> emitters;
    std::vector<EmissiveSphere> sphere_emitters;
    SceneFog fog;
    EnvironmentLight environment;  // what rays that leave the scene see
    LightSampler lights;           // for the physically based integrators
    SceneMipmaps mipmaps;          // texture filtering by ray cones
    RayCone camera_cone;           // camera_ray_cone's
    float ao_radius;               // ambient_occlusion_radius's

    RenderContext(const Scene& s, const TraceSettings& t, const Accelerator& a)
        : scene(s),
          settings(t),
          accelerator(a),
          emitters(collect_emissive_triangles(s)),
          sphere_emitters(collect_emissive_spheres(s)),
          fog(s, float(t.width) / float(t.height)),
          environment(s),
          lights(s, emitters, sphere_emitters, environment),
          mipmaps(s),
          camera_cone(camera_ray_cone(s.camera, t)),
          ao_radius(ambient_occlusion_radius(s, t.ao_radius)) {}
};

}  // namespace glint
