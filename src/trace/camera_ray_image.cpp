#include "trace/camera_ray_image.h"

#include <numeric>
#include <vector>

#include "core/parallel.h"
#include "trace/camera_rays.h"

namespace glint {

namespace {

Vec2 sample_offset(int index, int count, const uint32_t* row_permutation, Rng& rng) {
    if (count == 1) return Vec2(0.5f);
    return Vec2((float(index) + rng.next_float()) / float(count),
                (float(row_permutation[index]) + rng.next_float()) / float(count));
}

}  // namespace

Image render_camera_rays(const Scene& scene, const TraceSettings& settings, Progress* progress,
                         ImageContent content, const RayRadiance& radiance) {
    CameraRays camera(scene.camera, settings.width, settings.height);
    Image image(settings.width, settings.height, content);

    const int spp = settings.samples_per_pixel;
    parallel_for_tiles(
        settings.width, settings.height, 16,
        [&](const Tile& tile) {
            std::vector<uint32_t> rows(static_cast<size_t>(spp));
            for (int y = tile.y0; y < tile.y1; ++y) {
                for (int x = tile.x0; x < tile.x1; ++x) {
                    uint64_t pixel_index = uint64_t(y) * uint64_t(settings.width) + uint64_t(x);
                    Rng rng(settings.seed, pixel_index);
                    std::iota(rows.begin(), rows.end(), 0u);
                    for (int i = spp - 1; i > 0; --i)
                        std::swap(rows[size_t(i)], rows[rng.next_u32() % uint32_t(i + 1)]);
                    Color sum(0.0f);
                    for (int s = 0; s < spp; ++s) {
                        Vec2 film =
                            Vec2(float(x), float(y)) + sample_offset(s, spp, rows.data(), rng);
                        sum += radiance(camera.generate(film), rng);
                    }
                    image.at(x, y) = sum / float(spp);
                }
            }
        },
        [&](int64_t done, int64_t total) {
            if (progress) progress->update(done, total);
        });
    if (progress) progress->finish();
    return image;
}

}  // namespace glint
