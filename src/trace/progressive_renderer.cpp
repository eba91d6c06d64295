#include "trace/progressive_renderer.h"

#include <chrono>

#include "core/fnv1a.h"
#include "film/accumulator.h"
#include "film/checkpoint.h"
#include "scene/scene_fingerprint.h"

namespace glint {

namespace {

using Clock = std::chrono::steady_clock;

// Everything the image depends on but the pass count: a resumed render may ask for more passes
// than the one that wrote the checkpoint.
uint64_t checkpoint_fingerprint(const Scene& scene, const TraceSettings& s,
                                const std::string& method) {
    Fnv1a h;
    h.value(scene_fingerprint(scene));
    h.value(s.width);
    h.value(s.height);
    h.text(method);
    h.value(s.max_depth);
    h.value(s.light_samples);
    h.value(s.seed);
    h.value(s.next_event);
    h.value(s.filter);
    h.value(s.sampler);
    return h.hash();
}

}  // namespace

ProgressiveResult render_progressive(const Scene& scene, const TraceSettings& s,
                                     const std::string& method, const PassFunction& pass,
                                     Progress* progress, const ProgressiveOptions& options) {
    const uint64_t fingerprint = checkpoint_fingerprint(scene, s, method);
    Accumulator film =
        options.resume ? load_checkpoint(options.checkpoint_path, fingerprint, s.width, s.height)
                       : Accumulator(s.width, s.height);
    const uint32_t total = uint32_t(s.samples_per_pixel);
    auto last_checkpoint = Clock::now(), last_preview = Clock::now();
    auto seconds_since = [](Clock::time_point t) {
        return std::chrono::duration<double>(Clock::now() - t).count();
    };
    bool stopped = false;
    while (film.passes < total) {
        film.add_pass(pass(film.passes));
        if (progress) progress->update(film.passes, total);
        stopped = options.stop_requested && options.stop_requested();
        bool checkpoint_due = options.checkpoint_every >= 0.0 &&
                              seconds_since(last_checkpoint) >= options.checkpoint_every;
        if (!options.checkpoint_path.empty() && (checkpoint_due || stopped)) {
            save_checkpoint(options.checkpoint_path, film, fingerprint);
            last_checkpoint = Clock::now();
        }
        if (options.preview && options.preview_every >= 0.0 &&
            seconds_since(last_preview) >= options.preview_every) {
            options.preview(film.average());
            last_preview = Clock::now();
        }
        if (stopped) break;
    }
    if (!options.checkpoint_path.empty() && !stopped)
        save_checkpoint(options.checkpoint_path, film, fingerprint);
    if (progress) progress->finish();
    return {film.average(), film.passes, film.passes >= total};
}

}  // namespace glint
