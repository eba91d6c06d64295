#include "trace/progressive_renderer.h"

#include <tbb/parallel_for.h>

#include <chrono>

#include "core/fnv1a.h"
#include "core/parallel.h"
#include "film/accumulator.h"
#include "film/checkpoint.h"
#include "film/pixel_filter.h"
#include "scene/scene_fingerprint.h"
#include "trace/camera_rays.h"
#include "trace/light_tracer.h"
#include "trace/path_tracer.h"
#include "trace/sample_stream.h"

namespace glint {

namespace {

using Clock = std::chrono::steady_clock;

// Light paths are split into this many lanes per pass, each splatting into its own film; the
// lanes are summed in order, so the split, not the thread count, fixes the rounding.
constexpr int kLightLanes = 8;

class PassRenderer {
  public:
    PassRenderer(const RenderContext& ctx, ProgressiveIntegrator kind)
        : ctx_(ctx),
          kind_(kind),
          width_(ctx.settings.width),
          height_(ctx.settings.height),
          filter_(ctx.settings.filter),
          sampler_(ctx.settings.sampler),
          camera_(ctx.scene.camera, width_, height_),
          light_tracer_(ctx),
          pass_(width_, height_),
          lanes_(kind == ProgressiveIntegrator::kLight ? kLightLanes : 0, Image(width_, height_)) {}

    // The pass's estimate; the buffers are reused from pass to pass (valid until the next call).
    const Image& render(uint32_t pass) {
        return kind_ == ProgressiveIntegrator::kLight ? light_pass(pass) : path_pass(pass);
    }

  private:
    const Image& path_pass(uint32_t pass) {
        Image& image = pass_;
        const TraceSettings& s = ctx_.settings;
        const uint64_t pixels = uint64_t(width_) * uint64_t(height_);
        parallel_for_tiles(
            width_, height_, 16,
            [&](const Tile& tile) {
                for (int y = tile.y0; y < tile.y1; ++y)
                    for (int x = tile.x0; x < tile.x1; ++x) {
                        uint64_t pixel = uint64_t(y) * uint64_t(width_) + uint64_t(x);
                        SampleStream samples(sampler_, s.seed, pixel, pass, pixels);
                        Vec2 film = Vec2(float(x) + 0.5f, float(y) + 0.5f) +
                                    sample_filter_offset(filter_, samples.next_2d());
                        image.at(x, y) =
                            trace_path(ctx_, camera_.generate(film), samples, s.next_event);
                    }
            },
            [](int64_t, int64_t) {});
        return image;
    }

    const Image& light_pass(uint32_t pass) {
        const uint64_t paths = uint64_t(width_) * uint64_t(height_);
        for (Image& lane : lanes_) std::fill(lane.pixels.begin(), lane.pixels.end(), Color(0.0f));
        tbb::parallel_for(0, kLightLanes, [&](int lane) {
            uint64_t first = paths * uint64_t(lane) / kLightLanes,
                     last = paths * uint64_t(lane + 1) / kLightLanes;
            light_tracer_.trace(pass * paths + first, last - first, ctx_.settings.seed, filter_,
                                lanes_[size_t(lane)]);
        });
        Image& image = pass_;
        std::fill(image.pixels.begin(), image.pixels.end(), Color(0.0f));
        for (const Image& lane : lanes_)
            for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] += lane.pixels[i];
        return image;
    }

    const RenderContext& ctx_;
    ProgressiveIntegrator kind_;
    int width_, height_;
    PixelFilter filter_;
    SamplerKind sampler_;
    CameraRays camera_;
    LightTracer light_tracer_;
    Image pass_;                // this pass's estimate
    std::vector<Image> lanes_;  // light tracing: each lane's splats
};

// Everything the image depends on but the pass count: a resumed render may ask for more passes
// than the one that wrote the checkpoint.
uint64_t checkpoint_fingerprint(const Scene& scene, const TraceSettings& s,
                                ProgressiveIntegrator kind) {
    Fnv1a h;
    h.value(scene_fingerprint(scene));
    h.value(s.width);
    h.value(s.height);
    h.value(kind);
    h.value(s.max_depth);
    h.value(s.seed);
    h.value(s.next_event);
    h.value(s.filter);
    h.value(s.sampler);
    return h.hash();
}

}  // namespace

ProgressiveResult render_progressive(const RenderContext& context, ProgressiveIntegrator kind,
                                     Progress* progress, const ProgressiveOptions& options) {
    const TraceSettings& s = context.settings;
    const uint64_t fingerprint = checkpoint_fingerprint(context.scene, s, kind);
    Accumulator film = options.resume ? load_checkpoint(options.checkpoint_path, fingerprint)
                                      : Accumulator(s.width, s.height);
    const uint32_t total = uint32_t(s.samples_per_pixel);
    PassRenderer passes(context, kind);
    auto last_checkpoint = Clock::now(), last_preview = Clock::now();
    auto seconds_since = [](Clock::time_point t) {
        return std::chrono::duration<double>(Clock::now() - t).count();
    };
    bool stopped = false;
    while (film.passes < total) {
        film.add_pass(passes.render(film.passes));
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
