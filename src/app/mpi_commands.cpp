#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <optional>
#include <thread>

#include "app/farm_commands.h"
#include "app/interrupt.h"
#include "app/level_walk.h"
#include "core/error.h"
#include "core/file_writer.h"
#include "core/progress.h"
#include "core/thread_limit.h"
#include "farm/mpi_farm.h"
#include "render/method.h"

namespace glint {

namespace {

// Each process of a machine takes its share of the cores unless --threads says otherwise.
int threads_per_rank(int asked, const MpiFarm& farm) {
    if (asked > 0) return asked;
    return std::max(1, int(std::thread::hardware_concurrency()) / farm.local_size());
}

// Rank 0 says what went wrong, once; the others stay quiet (they load the same files).
void print_farm_report(const FarmReport& report, uint64_t shares) {
    fmt::print(
        stderr,
        "farm: {} ranks, {} chunks ({} shares), {:.1f} MiB received from the other ranks{}\n",
        report.ranks, report.chunks, shares, double(report.bytes_received) / (1 << 20),
        report.lost_ranks ? fmt::format(", {} ranks lost", report.lost_ranks) : "");
}

// What a rank does before the farm runs: a failure there (a scene missing on one node, an
// output rank 0 cannot write) is said and ends every rank, which would otherwise wait for it.
template <typename F>
auto or_abort(MpiFarm& farm, F&& prepare) {
    try {
        return prepare();
    } catch (const InputError& e) {
        fmt::print(stderr, "glint: error: {}\n", e.what());
        farm.abort(2);
    }
}

}  // namespace

int render_with_mpi(const RenderArgs& args) {
    MpiFarm farm;
    const bool root = farm.rank() == 0;
    const std::string checkpoint = args.output + ".checkpoint";
    PreparedRender job = or_abort(farm, [&] {
        PreparedRender prepared = prepare_render(args, root);
        if (root) {
            check_image_output(args.output);
            prepare_output(checkpoint);
        }
        return prepared;
    });
    ThreadLimit threads(threads_per_rank(args.threads, farm));
    std::optional<InterruptGuard> interrupts;
    if (root) interrupts.emplace();

    // Rank 0's film is the job's journal, so a job that loses a rank MPI cannot survive (mpirun
    // ends them all) resumes from what was collected.
    ProgressiveOptions resume;
    resume.resume = args.resume;
    resume.checkpoint_path = checkpoint;
    PartialFilm film = or_abort(
        farm, [&] { return root ? start_film(job.scene, job.settings, resume) : PartialFilm{}; });
    const uint32_t total = job_shares(job.settings);
    Progress progress("render", Progress::style_for(stderr, args.quiet || !root));
    FarmJob farm_job;
    farm_job.todo = ShareSet::all(total).minus(film.shares);
    const uint64_t todo = farm_job.todo.count();
    // Bands and lanes re-solve what the whole frame shares (a raster frame, radiosity, mlt's
    // bootstrap): one chunk per rank. Passes: guided.
    if (method_info(job.settings.method).shares != ShareKind::kPasses)
        farm_job.max_chunk = std::max<uint32_t>(1, (total + farm.size() - 1) / farm.size());
    farm_job.render = [&](const ShareSet& chunk) {
        return film_bytes(render_film_of(job, chunk, nullptr));
    };
    uint64_t collected = 0;
    // The journal costs rank 0 at most a tenth of its time: after a save that took d seconds the
    // next waits 9d (every chunk for small images; a 1080p film takes a while to write).
    using Clock = std::chrono::steady_clock;
    Clock::time_point next_save = Clock::now();
    auto journal = [&] {
        const Clock::time_point start = Clock::now();
        save_film(checkpoint, film);
        next_save = Clock::now() + 9 * (Clock::now() - start);
    };
    farm_job.collect = [&](const ShareSet& chunk, std::string_view bytes) {
        const std::string name = fmt::format("the result for shares {}", chunk.describe());
        if (!(add_film(film, bytes, name) == chunk))
            throw std::runtime_error("farm: a result of other shares");
        if (Clock::now() >= next_save) journal();
        collected += chunk.count();
        progress.update(int64_t(collected), int64_t(todo));
    };
    farm_job.stop_requested = [] { return InterruptGuard::requested(); };
    const FarmReport report = farm.run(farm_job, FarmOptions{args.mpi_timeout});
    if (!root) return 0;
    progress.finish();
    journal();  // what was collected, all of it: to resume from, or to extend later
    if (report.stopped) {
        fmt::print(stderr,
                   "interrupted: {} of {} shares collected in {}; the same command with "
                   "--resume completes it\n",
                   film.shares.count(), total, checkpoint);
        return 130;
    }
    write_image(args.output, film.image(), job.write);
    if (!args.quiet) {
        print_farm_report(report, todo);
        fmt::print(stderr, "wrote {}\n", args.output);
    }
    return 0;
}

int walk_with_mpi(const WalkArgs& args) {
    MpiFarm farm;
    const bool root = farm.rank() == 0;
    LevelWalk walk = or_abort(farm, [&] { return LevelWalk(args); });
    ThreadLimit threads(threads_per_rank(args.threads, farm));
    std::optional<InterruptGuard> interrupts;
    if (root) interrupts.emplace();
    FarmJob job;
    job.todo = ShareSet::all(uint32_t(walk.frames()));
    // Frames travel to rank 0 as linear floats, written there once, as one machine would.
    const size_t frame_bytes = size_t(walk.width()) * size_t(walk.height()) * sizeof(Color);
    job.render = [&](const ShareSet& chunk) {
        std::string bytes;
        for (uint32_t f : chunk.shares()) {
            CullStats stats;
            Image image;
            walk.render(int(f), stats, &image);
            bytes.append(reinterpret_cast<const char*>(image.pixels.data()), frame_bytes);
        }
        return bytes;
    };
    job.collect = [&](const ShareSet& chunk, std::string_view bytes) {
        if (bytes.size() != chunk.count() * frame_bytes)
            throw std::runtime_error("farm: a result of another size");
        size_t at = 0;
        for (uint32_t f : chunk.shares()) {
            Image image(walk.width(), walk.height());
            std::memcpy(image.pixels.data(), bytes.data() + at, frame_bytes);
            at += frame_bytes;
            const std::string name = walk.frame_path(int(f));
            prepare_output(name);
            write_image(name, image, walk.write_options());
            if (!args.quiet) fmt::print(stderr, "wrote {}\n", name);
        }
    };
    job.stop_requested = [] { return InterruptGuard::requested(); };
    const FarmReport report = farm.run(job, FarmOptions{args.mpi_timeout});
    if (!root) return 0;
    if (report.stopped) {
        fmt::print(stderr, "interrupted: not every frame was written\n");
        return 130;
    }
    if (!args.quiet) print_farm_report(report, uint64_t(walk.frames()));
    return 0;
}

}  // namespace glint
