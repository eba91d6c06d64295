#pragma once

#include <vector>

#include "core/math.h"
#include "shading/area_lights.h"
#include "shading/mip_texture.h"
#include "shading/polygon_irradiance.h"

namespace glint {

// The scene's emissive triangles as the rasterizer lights with them: runs of triangles that
// share a plane, a side and a radiance (a polygon's fan, a box's face) make one light, which
// casts its shadow from its centre.
struct RasterAreaLight {
    std::vector<Vec3> corners;  // three per triangle, world space
    Vec3 normal{0.0f};          // the emitting side's
    Color radiance{0.0f};
    bool two_sided = false;
    Vec3 center{0.0f};    // area-weighted
    float radius = 0.0f;  // of the disc of the same area, for soft shadows
};

// Every pixel sums every area light's triangles: past this many, only the most powerful light
// the scene in the rasterizer (the render command warns).
inline constexpr size_t kMaxRasterAreaLightTriangles = 256;

// An emission texture is taken at its mean (the mipmap's last level), over the whole triangle.
std::vector<RasterAreaLight> raster_area_lights(std::vector<EmissiveTriangle> triangles,
                                                const std::vector<MipTexture>& mips);

// ∫ L cos θ dω at p with unit normal n from the light, unshadowed: Lambert's closed form per
// triangle, clipped to p's horizon; nothing behind a one-sided light.
inline Color area_light_irradiance(const RasterAreaLight& light, Vec3 p, Vec3 n) {
    if (light.corners.empty()) return Color(0.0f);
    if (!light.two_sided && glm::dot(p - light.corners[0], light.normal) <= 0.0f)
        return Color(0.0f);
    float integral = 0.0f;
    for (size_t t = 0; t + 2 < light.corners.size(); t += 3)
        integral += polygon_cosine_integral(p, n, &light.corners[t], 3);
    return light.radiance * integral;
}

}  // namespace glint
