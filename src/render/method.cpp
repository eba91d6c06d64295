#include "render/method.h"

#include "core/error.h"
#include "render/radiosity_views.h"
#include "render/raster_view.h"
#include "render/ray_methods.h"

namespace glint {

namespace {

// Every ray method samples its pixels through the one pixel loop and film: the sampler and the
// filter reach them all.
constexpr uint32_t kRayBase =
    kImageOptions | kSampleOptions | kRayOptions | kFilterOption | kSamplerOption;
constexpr uint32_t kPathBase = kRayBase | kDepthOption;

// The one table of methods. Adding a method: its enum value, a row here, its entry function
// (in the file pair that implements it) and that file in src/CMakeLists.txt.
constexpr MethodInfo kMethods[] = {
    {Method::kNormals, "normals", "world-space shading normal of the first hit",
     kNeedsRayAccelerator, kRayBase, SampleCount::kPasses, true, false, false,
     ImageContent::kNormal, render_ray_integrator},
    {Method::kDepth, "depth", "distance from the eye to the first hit, in scene units",
     kNeedsRayAccelerator, kRayBase, SampleCount::kPasses, true, false, false,
     ImageContent::kDepth, render_ray_integrator},
    {Method::kRaycast, "raycast", "first hit with direct light, hard and soft shadows",
     kNeedsRayAccelerator, kRayBase | kLightSampleOption, SampleCount::kPasses, true, false, true,
     ImageContent::kRadiance, render_ray_integrator},
    {Method::kWhitted, "whitted", "recursive mirror reflection and Fresnel refraction",
     kNeedsRayAccelerator, kRayBase | kLightSampleOption | kDepthOption, SampleCount::kPasses,
     true, false, true, ImageContent::kRadiance, render_ray_integrator},
    {Method::kRaster, "raster", "the software rasterizer behind visibility culling",
     kNeedsRasterizer | kNeedsCuller, kImageOptions | kRasterOptions | kCullOptions,
     SampleCount::kIgnored, false, true, true, ImageContent::kRadiance, render_raster_view},
    {Method::kPath, "path", "path tracing with next-event estimation and MIS",
     kNeedsRayAccelerator, kPathBase | kNextEventOption, SampleCount::kPasses, true, false,
     false, ImageContent::kRadiance, render_ray_integrator},
    {Method::kLight, "light", "light tracing: paths from the lights, splatted through the camera",
     kNeedsRayAccelerator, kPathBase & ~kSamplerOption, SampleCount::kPasses, true, false, false,
     ImageContent::kRadiance, render_light_tracing},
    {Method::kMlt, "mlt", "Metropolis light transport in primary sample space",
     kNeedsRayAccelerator, kPathBase | kNextEventOption | kMltOptions, SampleCount::kMutations,
     false, false, false, ImageContent::kRadiance, render_metropolis},
    {Method::kRadiosity, "radiosity", "progressive refinement radiosity, shown by raster or rays",
     kNeedsRayAccelerator | kNeedsRasterizer, kRayBase | kRadiosityOptions,
     SampleCount::kPasses, false, false, false, ImageContent::kRadiance,
     render_radiosity_view},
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
