#include "render/renderer.h"

#include <unistd.h>

#include <string>

#include <fmt/core.h>

#include "core/error.h"
#include "render/method.h"
#include "render/render_job.h"

namespace glint {

namespace {

std::string methods_where_aovs() {
    std::string names;
    for (const MethodInfo& m : methods())
        if (m.options & kAovOption) names += (names.empty() ? "" : ", ") + std::string(m.name);
    return names;
}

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

void check_crop(const RenderSettings& settings) {
    const PixelRect& c = settings.crop;
    if (c.whole()) return;
    if (!(c.x0 >= 0 && c.y0 >= 0 && c.x0 < c.x1 && c.y0 < c.y1 && c.x1 <= settings.width &&
          c.y1 <= settings.height))
        throw InputError("", "crop",
                         fmt::format("{},{},{},{} is not a non-empty region of the {}x{} image "
                                     "(x0,y0,x1,y1 with 0 <= x0 < x1 <= width, 0 <= y0 < y1 <= "
                                     "height)",
                                     c.x0, c.y0, c.x1, c.y1, settings.width, settings.height));
}

void check_aovs(const RenderSettings& settings) {
    if (settings.aovs == 0) return;
    const MethodInfo& method = method_info(settings.method);
    if (!(method.options & kAovOption))
        throw InputError("", "aov",
                         std::string("integrator '") + method.name +
                             "' has no AOVs; the ray methods (" + methods_where_aovs() +
                             ") write them");
    if ((settings.aovs & aov_bit(Aov::kVariance)) && method.shares != ShareKind::kPasses)
        throw InputError("", "aov",
                         std::string("variance is that of the mean of a render's passes; '") +
                             method.name + "' does not render in passes");
}

RenderOutput render_with_aovs(const Scene& scene, const RenderSettings& settings,
                              Progress* progress, const ProgressiveOptions& progressive,
                              RenderStatus* status) {
    RenderStatus own_status;
    RenderStatus& out = status ? *status : own_status;
    out = RenderStatus{};
    check_image_fits(settings.width, settings.height, settings.samples_per_pixel);
    check_crop(settings);
    check_aovs(settings);
    PartialFilm film = start_film(scene, settings, progressive);
    PassMoments moments;
    ProgressiveOptions options = progressive;
    if (settings.aovs & aov_bit(Aov::kVariance)) options.moments = &moments;
    render_shares(scene, settings, ShareSet::all(job_shares(settings)), film, progress, options,
                  out);
    const PixelRect region = region_of(settings.crop, settings.width, settings.height);
    RenderOutput output{crop_image(film.image(), region), {}};
    if (settings.aovs == 0) return output;
    for (const ImageLayer& layer : out.aovs) output.layers.push_back(crop_layer(layer, region));
    if (settings.aovs & aov_bit(Aov::kVariance))
        output.layers.push_back(crop_layer(moments.variance_of_mean(film.shares.count()), region));
    return output;
}

Image render(const Scene& scene, const RenderSettings& settings, Progress* progress,
             const ProgressiveOptions& progressive, RenderStatus* status) {
    return render_with_aovs(scene, settings, progress, progressive, status).image;
}

}  // namespace glint
