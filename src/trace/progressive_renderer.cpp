#include "trace/progressive_renderer.h"

#include <chrono>

namespace glint {

bool render_passes(PartialFilm& film, const ShareSet& wanted, const PassFunction& pass,
                   Progress* progress, const ProgressiveOptions& options) {
    using Clock = std::chrono::steady_clock;
    const std::vector<uint32_t> todo = wanted.minus(film.shares).shares();
    auto last_checkpoint = Clock::now(), last_preview = Clock::now();
    auto seconds_since = [](Clock::time_point t) {
        return std::chrono::duration<double>(Clock::now() - t).count();
    };
    size_t done = 0;
    bool stopped = false;
    for (uint32_t p : todo) {
        const Image& image = pass(p);
        film.add_share(p, image);
        if (options.moments) options.moments->add(image);
        ++done;
        if (progress) progress->update(int64_t(done), int64_t(todo.size()));
        stopped = options.stop_requested && options.stop_requested() && done < todo.size();
        bool checkpoint_due = options.checkpoint_every >= 0.0 &&
                              seconds_since(last_checkpoint) >= options.checkpoint_every;
        if (!options.checkpoint_path.empty() && (checkpoint_due || stopped)) {
            save_film(options.checkpoint_path, film);
            last_checkpoint = Clock::now();
        }
        if (options.preview && options.preview_every >= 0.0 &&
            seconds_since(last_preview) >= options.preview_every) {
            options.preview(film.image());
            last_preview = Clock::now();
        }
        if (stopped) break;
    }
    if (!options.checkpoint_path.empty() && !stopped) save_film(options.checkpoint_path, film);
    if (progress) progress->finish();
    return !stopped;
}

}  // namespace glint
