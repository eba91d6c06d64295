#include "render/render_job.h"

#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/fnv1a.h"
#include "film/film.h"
#include "render/method.h"
#include "render/method_limits.h"
#include "render/renderer.h"
#include "scene/scene_checks.h"
#include "scene/scene_fingerprint.h"

namespace glint {

uint32_t job_shares(const RenderSettings& s) {
    switch (method_info(s.method).shares) {
        case ShareKind::kPasses:
            return uint32_t(s.samples_per_pixel);
        case ShareKind::kLanes:
            return uint32_t(kSplatLanes);
        case ShareKind::kBands:
            return uint32_t(band_count(s.height));
    }
    return 0;
}

uint64_t job_fingerprint(const Scene& scene, const RenderSettings& s) {
    Fnv1a h;
    h.value(scene_fingerprint(scene));
    h.value(s.method);
    h.value(s.width);
    h.value(s.height);
    h.value(region_of(s.crop, s.width, s.height));
    h.value(s.aovs);
    if (method_info(s.method).shares != ShareKind::kPasses) h.value(s.samples_per_pixel);
    h.value(s.seed);
    h.value(s.max_depth);
    h.value(s.light_samples);
    h.value(s.next_event);
    h.value(s.filter);
    h.value(s.sampler);
    h.value(s.accelerator);  // hits agree to within rounding, not bit for bit
    h.value(s.shading);
    h.value(s.local_viewer);
    h.value(s.fill_rule);
    h.value(s.shadows);
    h.value(s.shadow_map_size);
    h.value(s.msaa);
    h.value(s.pipeline);
    h.value(s.ao_radius);
    h.value(s.cull);
    h.value(s.level_overlay);
    h.value(s.mlt);
    h.value(s.radiosity);
    h.value(s.radiosity_view);
    return h.hash();
}

ShareSet part_shares(const RenderSettings& settings, const PartSpec& part) {
    if (part.parts < 1 || part.part >= part.parts)
        throw InputError("", "--part", "K/N needs 0 ≤ K < N");
    const uint32_t total = job_shares(settings);
    if (part.first_pass > 0 && method_info(settings.method).shares != ShareKind::kPasses)
        throw InputError("", "--first-pass",
                         "only the " + methods_where(&MethodInfo::progressive) +
                             " integrators render in passes that a later job can extend");
    if (part.first_pass >= total)
        throw InputError("", "--first-pass",
                         "is past the job's " + std::to_string(total) + " passes (--spp)");
    return ShareSet::interleaved(part.first_pass, total, part.part, part.parts);
}

PartialFilm start_film(const Scene& scene, const RenderSettings& settings,
                       const ProgressiveOptions& progressive) {
    PartialFilm film(method_info(settings.method).shares, settings.width, settings.height,
                     job_shares(settings));
    film.fingerprint = job_fingerprint(scene, settings);
    film.content = method_info(settings.method).output;
    film.exposure = settings.exposure;
    film.tone_map = settings.tone_map;
    if (!progressive.resume) return film;
    const std::string& path = progressive.checkpoint_path;
    std::error_code error;
    if (!std::filesystem::exists(path, error))
        throw InputError(path, "", "no checkpoint to resume from");
    PartialFilm saved = load_film(path);
    if (saved.fingerprint != film.fingerprint || saved.kind != film.kind ||
        saved.width != film.width || saved.height != film.height)
        throw InputError(path, "",
                         "the checkpoint was written by a render of another scene or with other "
                         "settings; render without --resume to start again");
    saved.job_shares = std::max(saved.job_shares, film.job_shares);
    saved.exposure = film.exposure;  // may change between runs: the output's, not the image's
    saved.tone_map = film.tone_map;
    return saved;
}

void render_shares(const Scene& scene, const RenderSettings& settings, const ShareSet& shares,
                   PartialFilm& film, Progress* progress, const ProgressiveOptions& progressive,
                   RenderStatus& status) {
    check_image_fits(settings.width, settings.height, settings.samples_per_pixel);
    check_crop(settings);
    check_aovs(settings);
    check_scene_coordinates(scene);
    check_camera_supported(scene.camera, settings.method);
    const MethodInfo& method = method_info(settings.method);
    std::unique_ptr<Accelerator> accelerator;
    if (method.needs_accelerator) accelerator = make_accelerator(scene, settings.accelerator);
    method.render({scene, settings, progress, progressive, shares, accelerator.get()}, film,
                  status);
    // The AOVs trace the same accelerator (every method with AOVs has one).
    if (const uint32_t geometric = settings.aovs & ~aov_bit(Aov::kVariance); geometric)
        status.aovs = render_geometric_aovs(scene, *accelerator, settings.trace(), geometric);
}

}  // namespace glint
