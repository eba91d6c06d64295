#pragma once

// What the visibility benchmarks and tests share: the exactly visible triangles of a frame (from an
// ID-buffer render without culling) and the statistics they report.

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "raster/raster_renderer.h"
#include "scene/scene.h"

namespace glint::test {

inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// The value below which a share q of v lies (nearest rank).
inline double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    if (v.empty()) return 0.0;
    return v[std::min(v.size() - 1, size_t(std::ceil(q * double(v.size())) - 1.0))];
}

inline double largest(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

// The same scene with every instance unlit in a colour of its own: instance i is red = i + 1.
inline Scene id_scene(const Scene& scene) {
    Scene ids = scene;
    ids.fog = FogSettings{};
    ids.materials.resize(1);
    for (size_t i = 0; i < ids.instances.size(); ++i) {
        Material m;
        m.unlit = true;
        m.base_color = Color(float(i + 1), 0.0f, 0.0f);
        ids.instances[i].material = ids.add_material(m);
        ids.instances[i].override_face_materials = true;
    }
    ids.background = Color(0.0f);
    return ids;
}

// The exactly visible triangles from `camera`: those of the instances with a pixel in the ID
// render (of id_scene) without culling.
inline uint64_t exactly_visible(RasterRenderer& id_renderer, const Camera& camera,
                                const std::vector<uint32_t>& triangles) {
    const Image& id = id_renderer.render(camera, RasterShading::kUnlit);
    std::set<uint32_t> visible;
    for (const Color& c : id.pixels)
        if (c.x > 0.5f) visible.insert(uint32_t(c.x + 0.5f) - 1);
    uint64_t exact = 0;
    for (uint32_t i : visible) exact += triangles[i];
    return exact;
}

}  // namespace glint::test
