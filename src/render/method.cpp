#include "render/method.h"

#include "core/error.h"
#include "render/radiosity_views.h"
#include "render/raster_view.h"
#include "render/ray_methods.h"

namespace glint {

namespace {

// Every ray method samples its pixels through the one pixel loop and film: the sampler and the
// filter reach them all.
constexpr uint32_t kRayBase = kImageOptions | kSampleOptions | kSeedOption | kRayOptions |
                              kFilterOption | kSamplerOption | kAovOption;
constexpr uint32_t kPathBase = kRayBase | kDepthOption;

// The one table of methods. Adding a method: the file pair that implements it, its enum value, a
// row here and its file in src/CMakeLists.txt. One that gives each camera ray its value names
// that function (a CameraRayIntegrator) with render_ray_integrator, and is progressive,
// checkpointed and sampled like every ray method.
constexpr MethodInfo kMethods[] = {
    {.method = Method::kNormals,
     .name = "normals",
     .summary = "world-space shading normal of the first hit",
     .needs_accelerator = true,
     .options = kRayBase,
     .samples = SampleCount::kPasses,
     .progressive = true,
     .shares = ShareKind::kPasses,
     .interruptible = true,
     .culls = false,
     .fog = false,
     .output = ImageContent::kNormal,
     .render = render_ray_integrator,
     .camera_ray = integrate_normals},
    {.method = Method::kDepth,
     .name = "depth",
     .summary = "distance from the eye to the first hit, in scene units",
     .needs_accelerator = true,
     .options = kRayBase,
     .samples = SampleCount::kPasses,
     .progressive = true,
     .shares = ShareKind::kPasses,
     .interruptible = true,
     .culls = false,
     .fog = false,
     .output = ImageContent::kDepth,
     .render = render_ray_integrator,
     .camera_ray = integrate_depth},
    {.method = Method::kRaycast,
     .name = "raycast",
     .summary = "first hit with direct light, hard and soft shadows",
     .needs_accelerator = true,
     .options = kRayBase | kLightSampleOption,
     .samples = SampleCount::kPasses,
     .progressive = true,
     .shares = ShareKind::kPasses,
     .interruptible = true,
     .culls = false,
     .fog = true,
     .output = ImageContent::kRadiance,
     .render = render_ray_integrator,
     .camera_ray = integrate_raycast},
    {.method = Method::kWhitted,
     .name = "whitted",
     .summary = "recursive mirror reflection and Fresnel refraction",
     .needs_accelerator = true,
     .options = kRayBase | kLightSampleOption | kDepthOption,
     .samples = SampleCount::kPasses,
     .progressive = true,
     .shares = ShareKind::kPasses,
     .interruptible = true,
     .culls = false,
     .fog = true,
     .output = ImageContent::kRadiance,
     .render = render_ray_integrator,
     .camera_ray = integrate_whitted},
    {.method = Method::kRaster,
     .name = "raster",
     .summary = "the software rasterizer behind visibility culling",
     .needs_accelerator = false,
     .options = kImageOptions | kSampleOptions | kRasterOptions | kCullOptions | kAoOption,
     .samples = SampleCount::kSupersamples,
     .progressive = false,
     .shares = ShareKind::kBands,
     .interruptible = false,
     .culls = true,
     .fog = true,
     .output = ImageContent::kRadiance,
     .render = render_raster_view},
    {.method = Method::kPath,
     .name = "path",
     .summary = "path tracing with next-event estimation and MIS",
     .needs_accelerator = true,
     .options = kPathBase | kNextEventOption,
     .samples = SampleCount::kPasses,
     .progressive = true,
     .shares = ShareKind::kPasses,
     .interruptible = true,
     .culls = false,
     .fog = false,
     .output = ImageContent::kRadiance,
     .render = render_ray_integrator,
     .camera_ray = integrate_path},
    {.method = Method::kLight,
     .name = "light",
     .summary = "light tracing: paths from the lights, splatted through the camera",
     .needs_accelerator = true,
     .options = kPathBase & ~kSamplerOption,
     .samples = SampleCount::kPasses,
     .progressive = true,
     .shares = ShareKind::kPasses,
     .interruptible = true,
     .culls = false,
     .fog = false,
     .output = ImageContent::kRadiance,
     .render = render_light_tracing},
    {.method = Method::kMlt,
     .name = "mlt",
     .summary = "Metropolis light transport in primary sample space",
     .needs_accelerator = true,
     .options = kPathBase | kNextEventOption | kMltOptions,
     .samples = SampleCount::kMutations,
     .progressive = false,
     .shares = ShareKind::kLanes,
     .interruptible = true,
     .culls = false,
     .fog = false,
     .output = ImageContent::kRadiance,
     .render = render_metropolis},
    {.method = Method::kRadiosity,
     .name = "radiosity",
     .summary = "progressive refinement radiosity, shown by raster or rays",
     .needs_accelerator = false,
     .options = (kRayBase & ~kAovOption) | kRadiosityOptions,
     .samples = SampleCount::kPasses,
     .progressive = false,
     .shares = ShareKind::kBands,
     .interruptible = true,
     .culls = false,
     .fog = false,
     .output = ImageContent::kRadiance,
     .render = render_radiosity_view},
    {.method = Method::kAo,
     .name = "ao",
     .summary = "ambient occlusion: unoccluded share of cosine-weighted rays within ao_radius",
     .needs_accelerator = true,
     .options = kRayBase | kAoOption,
     .samples = SampleCount::kPasses,
     .progressive = true,
     .shares = ShareKind::kPasses,
     .interruptible = true,
     .culls = false,
     .fog = false,
     .output = ImageContent::kRadiance,
     .render = render_ray_integrator,
     .camera_ray = integrate_ambient_occlusion},
};

constexpr bool table_in_enum_order() {
    for (size_t i = 0; i < std::size(kMethods); ++i)
        if (size_t(kMethods[i].method) != i) return false;
    return true;
}
static_assert(table_in_enum_order(), "kMethods must list the methods in the order of Method");

}  // namespace

std::span<const MethodInfo> methods() { return kMethods; }

const MethodInfo& method_info(Method method) { return kMethods[size_t(method)]; }

std::string method_names() {
    std::string names;
    for (const MethodInfo& m : kMethods) names += (names.empty() ? "" : ", ") + std::string(m.name);
    return names;
}

std::string method_help() {
    std::string help;
    for (const MethodInfo& m : kMethods) {
        const char* samples = m.samples == SampleCount::kPasses         ? "spp = passes"
                              : m.samples == SampleCount::kSupersamples ? "spp = supersamples"
                                                                        : "spp = mutations";
        help += "\n  " + std::string(m.name) + ": " + m.summary + " (" + samples +
                (m.progressive ? ", progressive" : "") + (m.culls ? ", culls" : "") +
                (m.fog ? ", fog" : "") + ")";
    }
    return help;
}

Method parse_method(const std::string& name, const std::string& file, const std::string& place) {
    for (const MethodInfo& m : kMethods)
        if (name == m.name) return m.method;
    throw InputError(file, place,
                     "unknown integrator '" + name + "' (available: " + method_names() + ")");
}

std::string methods_where(bool MethodInfo::*property) {
    std::string list, last;
    for (const MethodInfo& m : kMethods) {
        if (!(m.*property)) continue;
        if (!last.empty()) list += (list.empty() ? "" : ", ") + last;
        last = m.name;
    }
    return list.empty() ? last : list + " and " + last;
}

}  // namespace glint
