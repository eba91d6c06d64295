#include "trace/mlt_renderer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <vector>

#include "film/film.h"
#include "film/pixel_filter.h"
#include "shading/sampling.h"
#include "trace/camera_rays.h"
#include "trace/mlt_sampler.h"
#include "trace/path_tracer.h"
#include "trace/sample_stream.h"

namespace glint {

namespace {

// Progress is reported, and the lanes join, this many times.
constexpr uint64_t kRounds = 64;
// Stream numbers of each chain's mutations and acceptance decisions, apart from the bootstrap's.
constexpr uint64_t kChainStreams = 1ull << 62, kAcceptStreams = 3ull << 61;

// A path as a function of its primary samples: the first two place it on the film.
class PrimaryPath {
  public:
    explicit PrimaryPath(const RenderContext& ctx)
        : ctx_(ctx),
          camera_(ctx.scene.camera, ctx.settings.width, ctx.settings.height),
          width_(float(ctx.settings.width)),
          height_(float(ctx.settings.height)) {}

    template <typename Samples>
    Color operator()(Samples& samples, Vec2& film) const {
        Vec2 u = samples.next_2d();
        film = Vec2(std::min(u.x * width_, std::nextafter(width_, 0.0f)),
                    std::min(u.y * height_, std::nextafter(height_, 0.0f)));
        const Vec2 lens = camera_.uses_lens() ? samples.next_2d() : Vec2(0.5f);
        return trace_path(ctx_, camera_.generate(film, lens), samples, ctx_.settings.next_event);
    }

  private:
    const RenderContext& ctx_;
    CameraRays camera_;
    float width_, height_;
};

struct Chain {
    MltSampler samples;
    Rng acceptance;
    Color radiance;
    float contribution;  // f = luminance(radiance) > 0
    Vec2 film;
    uint64_t steps;  // mutations this chain makes in all
};

// Bootstrap path i: point i of one stratified sequence over the whole primary sample space (the
// sampler of `path`, as if the film were one pixel), so the normalisation converges much faster
// than with independent paths.
SampleStream bootstrap_stream(const TraceSettings& s, size_t i) {
    return SampleStream(s.sampler, s.seed, 0, uint32_t(i), 1);
}

// The cumulative luminance of the bootstrap paths (their sum is the last entry).
std::vector<double> bootstrap_cdf(const PrimaryPath& path, const TraceSettings& s) {
    const size_t bootstrap = size_t(s.mlt.bootstrap_samples);
    std::vector<double> cdf(bootstrap);
    tbb::parallel_for(size_t(0), bootstrap, [&](size_t i) {
        SampleStream samples = bootstrap_stream(s, i);
        Vec2 film;
        cdf[i] = luminance(path(samples, film));
    });
    for (size_t i = 1; i < bootstrap; ++i) cdf[i] += cdf[i - 1];
    return cdf;
}

// The chains, each started from a bootstrap path chosen in proportion to f and reproduced from
// that path's own stream, sharing `mutations` steps.
std::vector<std::optional<Chain>> start_chains(const PrimaryPath& path, const TraceSettings& s,
                                               const std::vector<double>& cdf, uint64_t mutations) {
    const MltSettings& mlt = s.mlt;
    const size_t chain_count = size_t(mlt.chains);
    std::vector<std::optional<Chain>> chains(chain_count);
    tbb::parallel_for(size_t(0), chain_count, [&](size_t c) {
        Rng own(s.seed, kChainStreams + c);
        double target = double(own.next_float()) * cdf.back();
        size_t index = size_t(std::upper_bound(cdf.begin(), cdf.end(), target) - cdf.begin());
        index = std::min(index, cdf.size() - 1);
        SampleStream stream = bootstrap_stream(s, index);
        RecordedSamples<SampleStream> recorded(stream);
        Vec2 film;
        Color radiance = path(recorded, film);
        MltSampler samples(recorded.values, own, mlt.sigma, mlt.large_step_probability);
        uint64_t steps = mutations / chain_count + (c < mutations % chain_count ? 1 : 0);
        chains[c].emplace(Chain{samples, Rng(s.seed, kAcceptStreams + c), radiance,
                                luminance(radiance), film, steps});
    });
    return chains;
}

// One mutation: splats the proposal (weight a) and the current state (weight 1 − a), Kelemen's
// expected values, and moves the chain; true when the proposal is accepted.
bool mutate(Chain& chain, const PrimaryPath& path, Film& lanes, int lane) {
    chain.samples.start_iteration();
    Vec2 proposed_film;
    Color proposed = path(chain.samples, proposed_film);
    float f = luminance(proposed);
    float a = chain.contribution > 0.0f ? std::min(1.0f, f / chain.contribution) : 1.0f;
    if (a > 0.0f) lanes.add_splat(lane, proposed_film, proposed * (a / f));
    if (a < 1.0f)
        lanes.add_splat(lane, chain.film, chain.radiance * ((1.0f - a) / chain.contribution));
    if (chain.acceptance.next_float() < a) {
        chain.samples.accept();
        chain.radiance = proposed;
        chain.contribution = f;
        chain.film = proposed_film;
        return true;
    }
    chain.samples.reject();
    return false;
}

}  // namespace

void render_mlt(const RenderContext& ctx, const ShareSet& lanes_wanted, PartialFilm& film,
                Progress* progress, MltStatistics* statistics,
                const std::function<bool()>& stop_requested) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const TraceSettings& s = ctx.settings;
    const PrimaryPath path(ctx);

    const std::vector<double> cdf = bootstrap_cdf(path, s);
    MltStatistics stats;
    stats.planned_rounds = uint32_t(kRounds);
    stats.normalization = cdf.empty() ? 0.0 : cdf.back() / double(cdf.size());
    const uint64_t mutations_per_pixel = uint64_t(s.samples_per_pixel);
    const uint64_t mutations = mutations_per_pixel * uint64_t(s.width) * uint64_t(s.height);
    const double pixels = double(s.width) * double(s.height);
    const std::vector<uint32_t> lanes_todo = lanes_wanted.minus(film.shares).shares();
    Film lanes(s.width, s.height, s.filter);
    lanes.clear_splats();
    if (stats.normalization > 0.0) {  // else no path found any light: the image is black
        std::vector<std::optional<Chain>> chains = start_chains(path, s, cdf, mutations);
        std::vector<uint64_t> accepted(kSplatLanes, 0);
        uint64_t made = 0;  // by all chains, for the scale of a stopped render
        for (uint64_t round = 0; round < kRounds; ++round, ++stats.rounds) {
            if (round > 0 && stop_requested && stop_requested()) break;
            tbb::parallel_for(size_t(0), lanes_todo.size(), [&](size_t i) {
                const int lane = int(lanes_todo[i]);
                auto [first, last] = lane_range(lane, chains.size());
                for (size_t c = first; c < last; ++c) {
                    Chain& chain = *chains[c];
                    uint64_t begin = chain.steps * round / kRounds,
                             end = chain.steps * (round + 1) / kRounds;
                    for (uint64_t step = begin; step < end; ++step)
                        accepted[size_t(lane)] += mutate(chain, path, lanes, lane);
                }
            });
            if (progress) progress->update(int64_t(round + 1), int64_t(kRounds));
        }
        for (uint32_t lane : lanes_todo) {
            auto [first, last] = lane_range(int(lane), chains.size());
            for (size_t c = first; c < last; ++c)
                stats.mutations += chains[c]->steps * stats.rounds / kRounds;
            stats.accepted += accepted[lane];
        }
        for (const std::optional<Chain>& chain : chains)
            made += chain->steps * stats.rounds / kRounds;
        // b / mutations per pixel when complete; a stopped render made fewer.
        film.scale = made ? stats.normalization * pixels / double(made) : 0.0;
    } else
        stats.rounds = stats.planned_rounds;
    for (uint32_t lane : lanes_todo) film.add_share(lane, lanes.lane(int(lane)));
    if (progress) progress->finish();
    stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (statistics) *statistics = stats;
}

Image render_mlt(const RenderContext& ctx, Progress* progress, MltStatistics* statistics,
                 const std::function<bool()>& stop_requested) {
    const TraceSettings& s = ctx.settings;
    PartialFilm film(ShareKind::kLanes, s.width, s.height, uint32_t(kSplatLanes));
    render_mlt(ctx, ShareSet::all(uint32_t(kSplatLanes)), film, progress, statistics,
               stop_requested);
    return film.image();
}

}  // namespace glint
