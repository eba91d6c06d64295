#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "film/image.h"
#include "film/partial_film.h"
#include "trace/integrator.h"

namespace glint {

struct RenderRequest;
struct RenderStatus;

// Every way glint turns a scene into pixels: the closed set the scene file's "integrator", the
// command line's --integrator, --help and the error messages all come from.
enum class Method : uint8_t {
    kNormals,
    kDepth,
    kRaycast,
    kWhitted,
    kRaster,
    kPath,
    kLight,
    kMlt,
    kRadiosity,
    kAo,
};

// What samples_per_pixel (--spp) counts for a method.
enum class SampleCount : uint8_t {
    kPasses,        // passes of one sample per pixel
    kMutations,     // Metropolis mutations per pixel
    kSupersamples,  // frames, each sampling every pixel at one more point, averaged
};

// The parts of RenderSettings a method reads; each option of the table (render_options.h)
// belongs to one, so an option a method does not read is reported, not silently dropped.
enum OptionGroup : uint32_t {
    kImageOptions = 1u << 0,       // width, height
    kSampleOptions = 1u << 1,      // spp
    kRayOptions = 1u << 2,         // accel
    kDepthOption = 1u << 3,        // max_depth
    kLightSampleOption = 1u << 4,  // light_samples
    kNextEventOption = 1u << 5,    // next_event
    kFilterOption = 1u << 6,       // filter
    kSamplerOption = 1u << 7,      // sampler
    kRasterOptions = 1u << 8,      // shading, local_viewer, fill_rule
    kCullOptions = 1u << 9,        // cull
    kMltOptions = 1u << 10,        // mlt/*
    kRadiosityOptions = 1u << 11,  // radiosity/*
    kAovOption = 1u << 12,         // aov
    kSeedOption = 1u << 13,        // seed
    kAoOption = 1u << 14,          // ao_radius
};

struct MethodInfo {
    Method method;
    const char* name;
    const char* summary;  // one line, for --help
    // The dispatcher builds a ray accelerator over the scene for it (RenderRequest::accelerator);
    // the rasterizer and the culler are the raster view's own, radiosity traces its patches.
    bool needs_accelerator;
    uint32_t options;  // OptionGroup: the settings it reads
    SampleCount samples;
    bool progressive;    // renders in passes: checkpoints, --resume, previews
    ShareKind shares;    // what its job is cut into for a farm's parts (film/partial_film.h)
    bool interruptible;  // Ctrl-C or kill ends it early and keeps the image so far
    bool culls;          // visibility culling, its statistics and debug views
    bool fog;            // applies the scene's fog
    ImageContent output;
    // Adds the shares request.shares to `film` (one of the job's: render/render_job.h).
    void (*render)(const RenderRequest& request, PartialFilm& film, RenderStatus& status);
    // Methods that give each camera ray its value (render = render_ray_integrator): that value.
    CameraRayIntegrator camera_ray = nullptr;
};

std::span<const MethodInfo> methods();
const MethodInfo& method_info(Method method);
// Throws InputError naming `file` and `place` for a name glint does not know.
Method parse_method(const std::string& name, const std::string& file, const std::string& place);
std::string method_names();  // "normals, depth, ..."
// A line per method: its name, summary, what spp counts and what it supports (for --help).
std::string method_help();
// "path and light", "raster": the methods with a property, for error messages.
std::string methods_where(bool MethodInfo::*property);

}  // namespace glint
