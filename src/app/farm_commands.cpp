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

// What glint merge keeps of a part once it is added: enough to name it in messages.
struct PartRecord {
    std::string name;
    ShareSet shares;
    uint32_t part, parts, job_shares;
};

// What the parts given lack, by part where they all come from one cut ("part 2/4 (passes 2, 6,
// …)"), else by share.
std::string missing_parts(const std::vector<PartRecord>& records, const PartialFilm& all) {
    const ShareSet missing = all.missing(0);
    const char* noun = all.kind == ShareKind::kPasses  ? "passes"
                       : all.kind == ShareKind::kLanes ? "lanes"
                                                       : "bands";
    std::set<uint32_t> cuts, given, jobs;
    for (const PartRecord& r : records) {
        cuts.insert(r.parts);
        given.insert(r.part);
        jobs.insert(r.job_shares);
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

void check_farm_flags(const RenderArgs& args) {
    const char* farm = args.mpi ? "--mpi" : "--part";
    const char* unsupported = args.stats        ? "--stats"
                              : args.stats_json ? "--stats-json"
                              : args.map        ? "--map"
                                                : nullptr;
    if (args.mpi && !unsupported)
        unsupported = args.preview_every      ? "--preview-every"
                      : args.checkpoint_every ? "--checkpoint-every"
                                              : nullptr;
    if (unsupported)
        throw InputError("", unsupported,
                         std::string("not with ") + farm +
                             (args.mpi && args.checkpoint_every
                                  ? " (rank 0 keeps OUTPUT.checkpoint itself)"
                                  : " (a frame's statistics and previews are one process's)"));
}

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
    // One part in memory at a time beside the sum: a farm's parts can be many and large.
    std::vector<PartRecord> records;
    PartialFilm all;
    std::string bytes;  // one file's, reused: a farm's parts can be many and large
    for (const std::string& name : args.films) {
        read_film_file(name, bytes);
        const PartialFilm header = film_header(bytes, name);
        const ShareSet repeated = header.shares.minus(header.shares.minus(all.shares));
        for (const PartRecord& r : records)
            if (!repeated.empty() && r.shares.intersects(repeated))
                throw InputError(name, "",
                                 "holds shares " + repeated.describe() + " that " + r.name +
                                     " holds too (a part given twice?)");
        add_film(all, bytes, name);
        records.push_back({name, header.shares, header.part, header.parts, header.job_shares});
    }
    // A film may hold some of the job (a merge tree: films of films); an image needs all of it.
    if (!to_film && !all.missing(0).empty())
        throw InputError("", "merge", missing_parts(records, all));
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
        fmt::print(stderr, "wrote {} ({} parts, {} shares)\n", args.output, records.size(),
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
