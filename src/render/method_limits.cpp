#include "render/method_limits.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "raster/area_light_shading.h"
#include "raster/shadow_maps.h"

namespace glint {

void check_camera_supported(const Camera& camera, Method method) {
    const bool draws = method == Method::kRaster || method == Method::kRadiosity;
    const char* name = method_info(method).name;
    if (draws && camera.projection == Projection::kEquirectangular)
        throw InputError("", "camera",
                         std::string(name) +
                             " projects triangles and cannot draw an equirectangular camera; "
                             "the ray methods (normals, depth, raycast, whitted, path, mlt) can");
    // Light tracing connects each light vertex to the one point of a pinhole.
    if (method == Method::kLight && !camera.is_pinhole())
        throw InputError("", "camera",
                         "light tracing needs a pinhole camera (perspective, aperture 0); "
                         "path and mlt render thin lenses, orthographic and equirectangular");
}

namespace {

// What the rasterizer's area lights leave out (raster/area_light_shading.h).
void report_raster_area_light_limits(const Scene& scene, Diagnostics& diagnostics) {
    const std::vector<EmissiveTriangle> emitters = collect_emissive_triangles(scene);
    if (emitters.empty()) return;
    if (emitters.size() > kMaxRasterAreaLightTriangles)
        diagnostics.warn("raster: " + std::to_string(emitters.size()) +
                         " emissive triangles; the " +
                         std::to_string(kMaxRasterAreaLightTriangles) +
                         " most powerful light the scene (the ray tracers take them all)");
    if (std::any_of(emitters.begin(), emitters.end(),
                    [](const EmissiveTriangle& t) { return t.texture >= 0; }))
        diagnostics.warn(
            "raster: textured emitters light the scene with their texture's mean colour");
    for (const Material& m : scene.materials)
        if (m.metallic_roughness) {
            diagnostics.warn("material '" + m.name +
                             "': raster reflects area lights from its diffuse base only (no "
                             "glossy highlight of an area light yet); path and raycast have it");
            break;
        }
}

// What the rasterizer's shadow maps leave out or shrink (raster/shadow_maps.h).
void report_shadow_limits(const Scene& scene, const RenderSettings& settings,
                          Diagnostics& diagnostics) {
    const size_t area_lights = raster_area_lights(collect_emissive_triangles(scene), {}).size();
    if (area_lights > kMaxShadowedAreaLights)
        diagnostics.warn("raster: " + std::to_string(area_lights) + " area lights; the " +
                         std::to_string(kMaxShadowedAreaLights) +
                         " most powerful cast shadows, the others light unshadowed");
    uint64_t maps = 6 * std::min(area_lights, kMaxShadowedAreaLights);
    for (const Light& light : scene.lights) maps += uint64_t(shadow_maps_of(light));
    const int side = shadow_map_side(maps, settings.shadow_map_size);
    if (side != settings.shadow_map_size)
        diagnostics.warn("raster: " + std::to_string(maps) + " shadow maps of " +
                         std::to_string(settings.shadow_map_size) + "² texels would pass 1 GiB; " +
                         "they are drawn at " + std::to_string(side) + "²");
}

}  // namespace

void report_method_limits(const Scene& scene, const RenderSettings& settings,
                          Diagnostics& diagnostics) {
    const bool draws = settings.method == Method::kRaster || settings.method == Method::kRadiosity;
    if (draws && scene.camera.aperture_radius > 0.0f)
        diagnostics.warn(std::string(method_info(settings.method).name) +
                         ": the camera's thin lens is drawn as a pinhole (no depth of field); "
                         "the ray methods render it");
    if (draws && scene.camera.projection == Projection::kOrthographic &&
        settings.cull > CullLevel::kFrustum)
        diagnostics.warn(
            "orthographic camera: visibility culling stops at the frustum (the "
            "portal, occluder and fog stages assume an eye point)");
    if (settings.method != Method::kRaster) return;
    if (settings.msaa > 1 &&
        (settings.shading == RasterShading::kNormals || settings.shading == RasterShading::kDepth ||
         settings.shading == RasterShading::kAo))
        diagnostics.warn("raster: the " +
                         std::string(name_of(kRasterShadingNames, settings.shading)) +
                         " shading keeps one sample per pixel; msaa " +
                         std::to_string(settings.msaa) + " is not used");
    if (settings.pipeline == RasterPipeline::kDeferred) {
        if (settings.shading != RasterShading::kPhong)
            diagnostics.warn("raster: the deferred pipeline lights the phong shading; the " +
                             std::string(name_of(kRasterShadingNames, settings.shading)) +
                             " shading is drawn forward");
        else if (settings.msaa > 1)
            diagnostics.warn("raster: deferred shading keeps one surface per pixel; msaa " +
                             std::to_string(settings.msaa) +
                             " is not used (--spp supersamples it)");
    }
    report_raster_area_light_limits(scene, diagnostics);
    if (settings.shadows != ShadowFilter::kOff) report_shadow_limits(scene, settings, diagnostics);
    size_t transmissive = 0;
    std::string first;
    for (const Material& m : scene.materials)
        if (m.transmission > 0.0f && transmissive++ == 0) first = m.name;
    if (transmissive == 0) return;
    diagnostics.warn(
        "material '" + first + "'" +
        (transmissive > 1 ? " and " + std::to_string(transmissive - 1) + " more" : "") +
        " transmit light: raster draws them opaque (no refraction); the ray "
        "tracers (whitted, path, light, mlt) refract");
}

}  // namespace glint
