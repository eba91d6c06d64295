#include "raster/area_light_shading.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace glint {

namespace {

bool joins(const RasterAreaLight& light, const EmissiveTriangle& t, Color radiance) {
    if (light.corners.empty()) return false;
    const float size = glm::length(t.e1) + glm::length(t.e2);
    return light.radiance == radiance && light.two_sided == t.two_sided &&
           glm::dot(light.normal, t.normal) > 0.9999f &&
           std::abs(glm::dot(t.p0 - light.corners[0], light.normal)) <= 1e-4f * size;
}

}  // namespace

std::vector<RasterAreaLight> raster_area_lights(std::vector<EmissiveTriangle> triangles,
                                                const std::vector<MipTexture>& mips) {
    if (triangles.size() > kMaxRasterAreaLightTriangles) {
        // The most powerful, in the scene's order (runs of one polygon stay together).
        std::vector<float> power;
        for (const EmissiveTriangle& t : triangles)
            power.push_back(t.area * max_component(t.radiance));
        std::vector<float> sorted = power;
        std::nth_element(sorted.begin(), sorted.begin() + (kMaxRasterAreaLightTriangles - 1),
                         sorted.end(), std::greater<float>());
        const float threshold = sorted[kMaxRasterAreaLightTriangles - 1];
        std::vector<EmissiveTriangle> kept;
        for (size_t i = 0; i < triangles.size() && kept.size() < kMaxRasterAreaLightTriangles; ++i)
            if (power[i] >= threshold) kept.push_back(triangles[i]);
        triangles = std::move(kept);
    }
    std::vector<RasterAreaLight> lights;
    std::vector<float> areas;
    for (const EmissiveTriangle& t : triangles) {
        Color radiance = t.radiance;
        if (t.texture >= 0 && size_t(t.texture) < mips.size())
            radiance *= Color(mips[size_t(t.texture)].levels().back().texel(0, 0));
        if (!joins(lights.empty() ? RasterAreaLight{} : lights.back(), t, radiance)) {
            lights.push_back({{}, t.normal, radiance, t.two_sided, Vec3(0.0f), 0.0f});
            areas.push_back(0.0f);
        }
        RasterAreaLight& light = lights.back();
        light.corners.insert(light.corners.end(), {t.p0, t.p0 + t.e1, t.p0 + t.e2});
        light.center += t.area * (t.p0 + (t.e1 + t.e2) / 3.0f);
        areas.back() += t.area;
    }
    for (size_t i = 0; i < lights.size(); ++i) {
        lights[i].center /= areas[i];
        lights[i].radius = std::sqrt(areas[i] / kPi);
    }
    return lights;
}

}  // namespace glint
