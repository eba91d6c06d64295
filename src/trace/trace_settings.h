#pragma once

#include <cstdint>

#include "film/image.h"
#include "film/pixel_filter.h"
#include "trace/sample_stream.h"

namespace glint {

// Metropolis light transport (`mlt`); the mutations per pixel are samples_per_pixel.
struct MltSettings {
    float large_step_probability = 0.3f;  // share of proposals that draw a whole new path
    float sigma = 0.01f;                  // deviation of a small step in primary sample space
    int bootstrap_samples = 100000;       // independent paths that estimate the normalisation
    int chains = 256;                     // Markov chains, started from bootstrap paths
};

// What the ray tracer's integrators read while rendering one image.
struct TraceSettings {
    int width = 640;  // pixels
    int height = 480;
    // Camera rays per pixel (normals, depth, raycast, whitted), passes (path, light) or
    // mutations per pixel (mlt).
    int samples_per_pixel = 1;
    uint64_t seed = 0;
    int max_depth = 8;  // Whitted recursion; scattering events of path and light
    // Shadow rays per emissive triangle per shading point (rounded to a square).
    int light_samples = 16;
    // The path tracer's next-event estimation (light sampling with MIS); off, lights are found
    // by BSDF sampling alone.
    bool next_event = true;
    PixelFilter filter = PixelFilter::kBox;     // reconstruction filter of path and light
    SamplerKind sampler = SamplerKind::kSobol;  // path's camera samples
    MltSettings mlt;
    // The pixels the camera-ray methods render (a crop window); the others render all and are
    // cropped after. Whole: all. Pixels keep their sample streams, so a crop is bit-identical
    // to its region of the whole image.
    PixelRect region;
    float ao_radius = 0.0f;  // ao: how far a ray finds occluders; 0: ambient_occlusion_radius's
};

}  // namespace glint
