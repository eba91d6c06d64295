#pragma once

#include <cstdint>
#include <string>

#include "core/math.h"

namespace glint {

// Metropolis light transport (`mlt`); the mutations per pixel are samples_per_pixel.
struct MltSettings {
    float large_step_probability = 0.3f;  // share of proposals that draw a whole new path
    float sigma = 0.01f;                  // deviation of a small step in primary sample space
    int bootstrap_samples = 100000;       // independent paths that estimate the normalisation
    int chains = 256;                     // Markov chains, started from bootstrap paths
};

// Progressive refinement radiosity (`radiosity`).
struct RadiositySettings {
    float patch_size = 0.0f;  // longest patch edge in scene units; 0: 1/12 of the scene's extent
    float threshold = 1e-3f;  // stop when the unshot power is below this share of the emitted
    int max_shots = 200000;   // and in any case after this many shots
    std::string view = "raster";  // how the solution is shown: raster (Gouraud), raycast
};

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
    std::string filter = "box";     // reconstruction filter of path and light: box, gaussian
    std::string sampler = "sobol";  // path's camera samples: sobol, independent
    // The rasterizer's visibility culling: none, frustum, portals, occluders, all.
    std::string cull = "all";
    bool level_overlay = false;  // raster: portals and anti-portals blended over the frame
    bool level_map = false;      // raster: also make a top-down map of the level (RenderStatus)
    MltSettings mlt;
    RadiositySettings radiosity;
};

}  // namespace glint
