#include "render/renderer.h"

#include <unistd.h>

#include <string>

#include "core/error.h"
#include "render/render_job.h"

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

Image render(const Scene& scene, const RenderSettings& settings, Progress* progress,
             const ProgressiveOptions& progressive, RenderStatus* status) {
    RenderStatus own_status;
    RenderStatus& out = status ? *status : own_status;
    out = RenderStatus{};
    check_image_fits(settings.width, settings.height, settings.samples_per_pixel);
    PartialFilm film = start_film(scene, settings, progressive);
    render_shares(scene, settings, ShareSet::all(job_shares(settings)), film, progress, progressive,
                  out);
    return film.image();
}

}  // namespace glint
