#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "film/image.h"
#include "io/scene_loader.h"
#include "scene/scene.h"
#include "support/bumpy_torus.h"
#include "support/test_support.h"

// Scenes and statistics shared by the tests of the physically based integrators.

namespace glint::test {

// A closed sphere of triangles whose front (emitting, reflecting) side faces inwards.
inline TriangleMesh inward_sphere(int nu, int nv, float radius) {
    TriangleMesh mesh;
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
            float phi = 2.0f * kPi * float(i) / float(nu), theta = kPi * float(j) / float(nv);
            mesh.positions.push_back(radius * Vec3(std::sin(theta) * std::cos(phi),
                                                   -std::cos(theta),
                                                   -std::sin(theta) * std::sin(phi)));
        }
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            uint32_t a = uint32_t(j * (nu + 1) + i), b = a + 1, c = a + uint32_t(nu + 1), d = c + 1;
            // Outward would be (a, b, d), (a, d, c): reversed, the front faces the centre.
            mesh.indices.insert(mesh.indices.end(), {a, d, b, a, c, d});
        }
    return mesh;
}

inline SceneJob furnace_scene(float albedo, Color emission, const std::string& integrator) {
    SceneJob scene;
    scene.settings.width = 24;
    scene.settings.height = 24;
    scene.settings.samples_per_pixel = 8;
    scene.settings.max_depth = 200;  // albedo^200 is far below the statistical error
    scene.settings.method = parse_method(integrator, "", "");
    scene.camera = Camera::look_at(Vec3(0.1f, 0.2f, 0.0f), Vec3(1, 0, -1), Vec3(0, 1, 0), 70.0f);
    scene.meshes.push_back(inward_sphere(24, 12, 1.0f));
    Material m;
    m.set_base_color(Color(albedo));
    m.emission = emission;
    Instance inst;
    inst.material = scene.add_material(m);
    scene.instances.push_back(inst);
    return scene;
}

struct Stats {
    double mean, error;  // the mean over pixels and its standard error
};

inline Stats channel_stats(const Image& image, int c, int x0 = 0, int y0 = 0, int x1 = -1,
                           int y1 = -1) {
    if (x1 < 0) x1 = image.width;
    if (y1 < 0) y1 = image.height;
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            double v = image.at(x, y)[c];
            sum += v;
            sum2 += v * v;
            ++n;
        }
    double mean = sum / n;
    return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

inline SceneJob cornell(int size, int spp, const std::string& integrator) {
    Diagnostics diagnostics;
    SceneJob scene;
    static_cast<Scene&>(scene) =
        load_scene((shared_dir() / "scenes/cornell-box/cornell-box.obj").string(), diagnostics);
    scene.camera =
        Camera::look_at(Vec3(278, 273, -800), Vec3(278, 273, 0), Vec3(0, 1, 0), 39.3077f);
    scene.settings.width = scene.settings.height = size;
    scene.settings.samples_per_pixel = spp;
    scene.settings.max_depth = 5;
    scene.settings.method = parse_method(integrator, "", "");
    return scene;
}

// The mean of a region over two renders with different seeds, and its standard error from the
// renders' per-pixel differences (each difference has twice a pixel's noise variance), so the
// error measures noise only, not how the image varies across the region.
inline Stats two_render_mean(const Image& first, const Image& second, int c, int x0, int y0, int x1,
                             int y1) {
    double sum = 0.0, squared_differences = 0.0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            double a = first.at(x, y)[c], b = second.at(x, y)[c];
            sum += a + b;
            squared_differences += (a - b) * (a - b);
            ++n;
        }
    return {sum / (2.0 * n), std::sqrt(squared_differences) / (2.0 * n)};
}

}  // namespace glint::test
