#include "render/method_limits.h"

#include <string>

namespace glint {

void report_method_limits(const Scene& scene, const RenderSettings& settings,
                          Diagnostics& diagnostics) {
    if (settings.method != Method::kRaster) return;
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
