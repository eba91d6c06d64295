#include "trace/texture_footprint.h"

#include <gtest/gtest.h>

#include "support/test_support.h"

// Ray cones in the ray tracers: at one sample per pixel a fine checkerboard receding to the
// horizon aliases into moiré when read at level 0; read at the level of each pixel's footprint it
// shows the grey the pixel really averages to.

namespace glint {
namespace {

// A 40 × 40 floor with a 512² checkerboard repeated 8 times, seen at a grazing angle, lit by an
// ambient light only (the texture is all there is to see).
test::SceneJob checker_floor(bool mipmaps, const char* integrator, int spp) {
    test::SceneJob job;
    Texture checker;
    checker.width = checker.height = 512;
    checker.texels.resize(512 * 512);
    for (int y = 0; y < 512; ++y)
        for (int x = 0; x < 512; ++x)
            checker.texels[size_t(y * 512 + x)] =
                Vec4(Vec3(((x / 4 + y / 4) % 2) ? 1.0f : 0.0f), 1);
    checker.sampler.mipmaps = mipmaps;
    job.textures.push_back(checker);
    Material m;
    m.set_base_color(Color(1.0f));
    m.base_color_map.texture = 0;
    m.unlit = true;
    const int32_t material = job.add_material(m);
    TriangleMesh floor;
    floor.positions = {{-20, 0, 20}, {20, 0, 20}, {20, 0, -20}, {-20, 0, -20}};
    floor.uvs = {{0, 0}, {8, 0}, {8, 8}, {0, 8}};
    floor.indices = {0, 1, 2, 0, 2, 3};
    job.meshes.push_back(floor);
    Instance inst;
    inst.kind = ShapeKind::kMesh;
    inst.material = material;
    job.instances.push_back(inst);
    job.camera = Camera::look_at(Vec3(0, 1, 18), Vec3(0, 0, 0), Vec3(0, 1, 0), 40.0f);
    job.has_camera = true;
    job.settings.method = parse_method(integrator, "", "");
    job.settings.width = 96;
    job.settings.height = 64;
    job.settings.samples_per_pixel = spp;
    return job;
}

// Mean squared error over the floor (the lower half of the image).
double floor_error(const Image& image, const Image& reference) {
    double sum = 0.0;
    int n = 0;
    for (int y = image.height / 2; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x, ++n) {
            const float d = image.at(x, y).x - reference.at(x, y).x;
            sum += double(d) * d;
        }
    return sum / n;
}

TEST(RayCones, OneSamplePerPixelShowsWhatThePixelAverages) {
    for (const char* integrator : {"raycast", "whitted", "path"}) {
        SCOPED_TRACE(integrator);
        // The truth: 256 samples per pixel of level 0 (box-filtered supersampling).
        const Image truth = test::render(checker_floor(false, integrator, 256), 0, nullptr);
        const Image aliased = test::render(checker_floor(false, integrator, 1), 0, nullptr);
        const Image filtered = test::render(checker_floor(true, integrator, 1), 0, nullptr);
        const double aliased_error = floor_error(aliased, truth);
        const double filtered_error = floor_error(filtered, truth);
        EXPECT_GT(aliased_error, 0.02);                   // the moiré is there to remove
        EXPECT_LT(filtered_error, 0.05 * aliased_error);  // measured: 0.0019 against 0.17
    }
}

}  // namespace
}  // namespace glint
