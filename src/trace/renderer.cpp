#include "trace/renderer.h"

#include <fmt/core.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <optional>

#include <algorithm>
#include <numeric>

#include "core/error.h"
#include "core/parallel.h"
#include "core/rng.h"
#include "raster/raster_renderer.h"
#include "trace/camera_rays.h"
#include "trace/integrator.h"
#include "trace/mlt_renderer.h"

namespace glint {

namespace {

std::string fmt_resolution(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

void check_image_fits(int width, int height, int samples_per_pixel) {
    constexpr int kMaxSide = 1 << 16;
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
        throw InputError(
            "", "resolution",
            fmt_resolution(width, height) + " is outside 1.." + std::to_string(kMaxSide));
    if (samples_per_pixel < 1)
        throw InputError("", "samples per pixel",
                         "must be at least 1, got " + std::to_string(samples_per_pixel));
    // The float film plus the 8-bit copy for PNG output must fit in half of physical memory.
    double bytes = double(width) * double(height) * (sizeof(Color) + 3.0);
    double memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
    if (memory > 0.0 && bytes > 0.5 * memory)
        throw InputError("", "resolution",
                         fmt_resolution(width, height) + " needs " +
                             std::to_string(int64_t(bytes / (1 << 20))) +
                             " MiB, more than half of this machine's memory");
}

namespace {

// Sample positions within a pixel: the centre for one sample, otherwise N-rooks (Latin
// hypercube) stratification, which stratifies both axes for any sample count.
Vec2 sample_offset(int index, int count, const uint32_t* row_permutation, Rng& rng) {
    if (count == 1) return Vec2(0.5f);
    return Vec2((float(index) + rng.next_float()) / float(count),
                (float(row_permutation[index]) + rng.next_float()) / float(count));
}

}  // namespace

Image render(const Scene& scene, int threads, Progress* progress, AcceleratorKind accelerator_kind,
             const ProgressiveOptions& progressive, RenderStatus* status) {
    if (status) *status = RenderStatus{};
    const RenderSettings& settings = scene.settings;
    check_image_fits(settings.width, settings.height, settings.samples_per_pixel);
    IntegratorKind kind = parse_integrator(settings.integrator);
    if (kind == IntegratorKind::kRaster) {
        std::optional<tbb::global_control> limit;
        if (threads > 0)
            limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(threads));
        Image image = render_raster(scene, parse_raster_shading(settings.shading));
        if (progress) progress->finish();
        return image;
    }
    std::unique_ptr<Accelerator> accelerator = make_accelerator(scene, accelerator_kind);
    RenderContext context(scene, *accelerator);
    if (kind == IntegratorKind::kMlt) {
        MltStatistics stats;
        Image image = render_mlt(context, threads, progress, &stats);
        if (status)
            status->report = fmt::format(
                "mlt: normalisation b = {:.6g}, {} mutations, {:.1f}% accepted, {:.2f} s",
                stats.normalization, stats.mutations,
                stats.mutations ? 100.0 * double(stats.accepted) / double(stats.mutations) : 0.0,
                stats.seconds);
        return image;
    }
    if (kind == IntegratorKind::kPath || kind == IntegratorKind::kLight) {
        ProgressiveResult result =
            render_progressive(context, kind, threads, progress, progressive);
        if (status) *status = {result.complete, result.passes, ""};
        return std::move(result.image);
    }
    CameraRays camera(scene.camera, settings.width, settings.height);
    Image image(settings.width, settings.height, integrator_content(kind));

    const int spp = settings.samples_per_pixel;
    parallel_for_tiles(
        settings.width, settings.height, 16, threads,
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
                        sum += integrate(kind, context, camera.generate(film), rng);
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
