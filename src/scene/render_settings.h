#pragma once

#include <cstdint>
#include <string>

#include "core/math.h"

namespace glint {

struct RenderSettings {
    int width = 640;
    int height = 480;
    int samples_per_pixel = 1;
    std::string integrator = "normals";
    std::string shading =
        "phong";  // the rasterizer's shader: phong, gouraud, unlit, ambient, normals, depth, uv
    int max_depth = 8;
    int light_samples =
        16;  // shadow rays per emissive triangle per shading point (rounded to a square)
    uint64_t seed = 0;
    Color background{0.0f};  // linear RGB radiance of rays that leave the scene
    // The rasterizer's fixed-function specular: true takes the view vector from each point to
    // the eye (Direct3D 9's default, and what the ray tracer always does); false takes the
    // camera's backward axis everywhere, OpenGL's default infinite viewer
    // (GL_LIGHT_MODEL_LOCAL_VIEWER false).
    bool local_viewer = true;
    // The path tracer's next-event estimation (light sampling with MIS); off, lights are found
    // by BSDF sampling alone.
    bool next_event = true;
    std::string filter = "box";  // reconstruction filter of path and light: box, gaussian
    std::string sampler = "sobol";  // path's camera samples: sobol, independent
};

}  // namespace glint
