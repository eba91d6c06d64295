#pragma once

#include <cstdint>
#include <functional>

#include "core/progress.h"
#include "film/image.h"
#include "film/partial_film.h"
#include "trace/render_context.h"

namespace glint {

struct MltStatistics {
    double normalization = 0.0;  // b: the mean luminance over the whole film, from the bootstrap
    uint64_t mutations = 0;      // made (fewer than planned when stopped)
    uint64_t accepted = 0;
    double seconds = 0.0;
    uint32_t rounds = 0, planned_rounds = 0;  // the lanes join after each round
    bool complete() const { return rounds == planned_rounds; }
};

// Primary-sample-space Metropolis light transport (Kelemen et al. 2002) over `path`'s paths,
// next-event estimation included. The target function is the luminance f of a path's
// contribution; its film position is the path's first two numbers, so the chains wander over
// the whole image and spend their mutations where the light is.
//
//   1. Bootstrap: settings.mlt.bootstrap_samples independent paths give b = E[f], the
//      normalisation that makes the image's brightness unbiased, and the chains' first states,
//      chosen in proportion to f (so no chain needs a burn-in).
//   2. settings.mlt.chains chains share samples_per_pixel × width × height mutations, each a
//      large step with probability settings.mlt.large_step_probability, else a small step of
//      deviation settings.mlt.sigma; both the proposal (weight a) and the current state
//      (weight 1 − a) are splatted, Kelemen's expected values, scaled by b / (f · mutations per
//      pixel).
//
// Chains run in a fixed number of lanes (kSplatLanes), each splatting into its own image; the
// lanes are the job's shares (ShareKind::kLanes): `film` receives the lanes of `lanes`, added
// exactly, and the scale that makes their sum the image, so lanes rendered apart (a farm's
// parts) add up to the image of one render. It depends on the seed and the settings, not on
// the thread count.
//
// `stop_requested` (Ctrl-C) is asked after every round; a stopped render's scale counts the
// mutations it made, so its image is as bright as the full one, only noisier.
void render_mlt(const RenderContext& context, const ShareSet& lanes, PartialFilm& film,
                Progress* progress, MltStatistics* statistics = nullptr,
                const std::function<bool()>& stop_requested = {});
// All lanes: the image.
Image render_mlt(const RenderContext& context, Progress* progress,
                 MltStatistics* statistics = nullptr,
                 const std::function<bool()>& stop_requested = {});

}  // namespace glint
