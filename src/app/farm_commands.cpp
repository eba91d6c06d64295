#include "app/farm_commands.h"

#include <fmt/core.h>

#include <set>

#include "app/interrupt.h"
#include "core/error.h"
#include "core/file_writer.h"
#include "core/thread_limit.h"

namespace glint {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// What the parts given lack, by part where they all come from one cut ("part 2/4 (passes 2, 6,
// …)"), else by share.
std::string missing_parts(const std::vector<PartialFilm>& films, const PartialFilm& all) {
    const ShareSet missing = all.missing(0);
    const char* noun = films[0].kind == ShareKind::kPasses  ? "passes"
                       : films[0].kind == ShareKind::kLanes ? "lanes"
                                                            : "bands";
    std::set<uint32_t> cuts, given, jobs;
    for (const PartialFilm& f : films) {
        cuts.insert(f.parts);
        given.insert(f.part);
        jobs.insert(f.job_shares);
    }
    std::string sizes;
    for (uint32_t j : jobs) sizes += (sizes.empty() ? "" : " and ") + std::to_string(j);
    // Passes of jobs of several spp are an extension only when they fit together.
    const std::string origin =
        jobs.size() > 1 ? " (the parts come from jobs of " + sizes + " " + noun + ")" : "";
    std::string parts;
    if (cuts.size() == 1 && *cuts.begin() > 1)
        for (uint32_t k = 0; k < *cuts.begin(); ++k)
            if (!given.count(k))
                parts += (parts.empty() ? "" : ", ") + fmt::format("{}/{}", k, *cuts.begin());
    return (parts.empty() ? std::string("the parts lack ") : "missing part " + parts + ": ") +
           noun + " " + missing.describe() + " of " + std::to_string(all.job_shares) + origin;
}

}  // namespace

PartSpec parse_part(const std::string& text, const std::string& flag) {
    PartSpec spec;
    unsigned long k = 0, n = 0;
    char slash = 0;
    int used = 0;
    if (std::sscanf(text.c_str(), "%lu%c%lu%n", &k, &slash, &n, &used) != 3 || slash != '/' ||
        size_t(used) != text.size() || n < 1 || k >= n || n > (1u << 22))
        throw InputError("", flag, "expected K/N with 0 ≤ K < N, such as 0/4; got '" + text + "'");
    spec.part = uint32_t(k);
    spec.parts = uint32_t(n);
    return spec;
}

PartialFilm render_film_of(const PreparedRender& job, const ShareSet& shares, Progress* progress) {
    const ProgressiveOptions options;  // no checkpoints, no stops: a chunk is rendered whole
    PartialFilm film = start_film(job.scene, job.settings, options);
    RenderStatus status;
    render_shares(job.scene, job.settings, shares, film, progress, options, status);
    return film;
}

int render_part(const RenderArgs& args, PreparedRender& job) {
    PartSpec spec = parse_part(*args.part, "--part");
    spec.first_pass = args.first_pass;
    if (!ends_with(args.output, ".glintfilm"))
        throw InputError("", "-o", "a part is written as a film for glint merge: PART.glintfilm");
    const ShareSet shares = part_shares(job.settings, spec);
    prepare_output(args.output);
    if (!job.progressive.checkpoint_path.empty()) prepare_output(job.progressive.checkpoint_path);
    ThreadLimit threads(args.threads);
    InterruptGuard interrupts;
    job.progressive.stop_requested = [] { return InterruptGuard::requested(); };
    Progress progress("render", Progress::style_for(stderr, args.quiet));
    PartialFilm film = start_film(job.scene, job.settings, job.progressive);
    film.part = spec.part;
    film.parts = spec.parts;
    RenderStatus status;
    render_shares(job.scene, job.settings, shares, film, &progress, job.progressive, status);
    if (!status.complete) {
        fmt::print(stderr, "interrupted after {}: {} not written{}\n", status.done, args.output,
                   job.progressive.checkpoint_path.empty()
                       ? ""
                       : "; --resume continues from " + job.progressive.checkpoint_path);
        return 130;
    }
    save_film(args.output, film);
    if (!args.quiet)
        fmt::print(stderr, "wrote {} (part {}/{}: {} of {} {})\n", args.output, spec.part,
                   spec.parts, film.shares.count(), job_shares(job.settings),
                   film.kind == ShareKind::kPasses  ? "passes"
                   : film.kind == ShareKind::kLanes ? "lanes"
                                                    : "bands");
    return 0;
}

void add_merge_options(CLI::App& cmd, MergeArgs& a) {
    cmd.add_option("films", a.films, "The parts (.glintfilm) of one job, in any order")->required();
    cmd.add_option("-o,--output", a.output,
                   "The image (.png, .exr, .pfm), or one film of all the parts (.glintfilm)")
        ->required();
    cmd.add_flag("--exr-half", a.exr_half, "Write EXR channels as half floats");
    cmd.add_flag("--png-linear", a.png_linear,
                 "PNG holds clamped linear values, no exposure, tone map or sRGB");
    cmd.add_flag("--dither", a.dither, "Dither before 8-bit PNG output against banding");
    cmd.add_flag("-q,--quiet", a.quiet, "No summary line");
}

int run_merge(const MergeArgs& args) {
    const bool to_film = ends_with(args.output, ".glintfilm");
    if (to_film)
        prepare_output(args.output);
    else
        check_image_output(args.output);
    std::vector<PartialFilm> films;
    for (const std::string& name : args.films) films.push_back(load_film(name));
    PartialFilm all = films[0];
    for (size_t i = 1; i < films.size(); ++i) {
        const ShareSet repeated = films[i].shares.minus(films[i].shares.minus(all.shares));
        if (!repeated.empty())
            for (size_t j = 0; j < i; ++j)
                if (films[j].shares.intersects(repeated))
                    throw InputError(args.films[i], "",
                                     "holds shares " + repeated.describe() + " that " +
                                         args.films[j] + " holds too (a part given twice?)");
        all.add(films[i], args.films[i]);
    }
    if (!all.missing(0).empty()) throw InputError("", "merge", missing_parts(films, all));
    if (to_film) {
        all.part = 0;
        all.parts = 1;
        save_film(args.output, all);
    } else {
        write_image(args.output, all.image(),
                    ImageWriteOptions{all.exposure, all.tone_map, args.exr_half, args.png_linear,
                                      args.dither});
    }
    if (!args.quiet)
        fmt::print(stderr, "wrote {} ({} parts, {} shares)\n", args.output, films.size(),
                   all.shares.count());
    return 0;
}

#ifndef GLINT_HAVE_MPI
int render_with_mpi(const RenderArgs&) {
    throw InputError("", "--mpi", "this glint was built without MPI (install libopenmpi-dev)");
}
int walk_with_mpi(const WalkArgs&) {
    throw InputError("", "--mpi", "this glint was built without MPI (install libopenmpi-dev)");
}
#endif

}  // namespace glint
