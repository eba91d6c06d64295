#pragma once

#include <cstdint>

#include "core/progress.h"
#include "film/partial_film.h"
#include "render/render_request.h"

namespace glint {

// A render as a job that can be cut into parts (a farm's, docs/farm.md): its shares (passes,
// lanes or bands: the method's ShareKind), its fingerprint, and the films its parts fill. The
// parts' films add up exactly, so any cut gives the image of the uncut render bit for bit.

// Which `--part K/N` of a job, and for progressive methods the first pass of the job's share
// (a finished render extended by passes [first_pass, spp) later).
struct PartSpec {
    uint32_t part = 0, parts = 1;
    uint32_t first_pass = 0;
};

uint32_t job_shares(const RenderSettings& settings);
// Everything the image depends on: the scene, the method and its settings (the seed
// included), but not the pass count of progressive methods, which a later part may extend.
uint64_t job_fingerprint(const Scene& scene, const RenderSettings& settings);
// Part K of N: interleaved shares (passes K, K + N, …; bands alike; lanes alike). Throws
// InputError for K ≥ N, N = 0 or a first pass the method does not have.
ShareSet part_shares(const RenderSettings& settings, const PartSpec& part);
// An empty film of the job, or with `progressive.resume` the one at progressive's checkpoint
// path (refused unless it is of this job).
PartialFilm start_film(const Scene& scene, const RenderSettings& settings,
                       const ProgressiveOptions& progressive);
// Adds `shares` of the job to `film` (start_film's), through the method table.
void render_shares(const Scene& scene, const RenderSettings& settings, const ShareSet& shares,
                   PartialFilm& film, Progress* progress, const ProgressiveOptions& progressive,
                   RenderStatus& status);

}  // namespace glint
