#include "farm/mpi_farm.h"

#include <fmt/core.h>
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <thread>
#include <vector>

#include "core/error.h"
#include "farm/chunking.h"
#include "farm/local_worker.h"

namespace glint {

namespace {

using Clock = std::chrono::steady_clock;

// What crosses the network: requests, chunks (share ranges), results (the chunk's ranges, then
// the job's bytes for it), heartbeats, errors and the end.
enum Tag : int { kRequest = 1, kAssign, kResult, kHeartbeat, kError, kDone };

constexpr auto kHeartbeatPeriod = std::chrono::milliseconds(500);

void send(const std::string& bytes, int to, Tag tag) {
    if (bytes.size() > size_t(INT_MAX))
        throw InputError("", "--mpi", "a chunk's result is over 2 GiB; use fewer pixels per job");
    MPI_Send(bytes.data(), int(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

std::string receive(const MPI_Status& probed) {
    int count = 0;
    MPI_Get_count(&probed, MPI_BYTE, &count);
    std::string bytes(size_t(count), '\0');
    MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return bytes;
}

struct Rank {
    bool lost = false;
    bool idle = false;
    ShareSet assigned;
    Clock::time_point heard = Clock::now();
};

}  // namespace

MpiFarm::MpiFarm() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided);
    // A lost rank must come back as an error (or silence), not end rank 0.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    if (provided < MPI_THREAD_MULTIPLE) {
        MPI_Finalize();
        throw InputError("", "--mpi",
                         "this MPI library has no MPI_THREAD_MULTIPLE (the heartbeats need it)");
    }
}

MpiFarm::~MpiFarm() { MPI_Finalize(); }

int MpiFarm::local_size() const {
    const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    const int n = local ? std::atoi(local) : 0;
    return n > 0 ? n : 1;
}

FarmReport MpiFarm::run(const FarmJob& job, const FarmOptions& options) {
    if (rank_ == 0) return coordinate(job, options);
    work(job);
    return {};
}

FarmReport MpiFarm::coordinate(const FarmJob& job, const FarmOptions& options) {
    FarmReport report;
    report.ranks = size_;
    ShareSet pending = job.todo;
    std::vector<Rank> ranks(static_cast<size_t>(size_));
    LocalWorker local(job.render);
    ShareSet local_assigned;
    const int workers = size_;
    auto finish = [&] {
        for (int r = 1; r < size_; ++r)
            if (!ranks[size_t(r)].lost) MPI_Send(nullptr, 0, MPI_BYTE, r, kDone, MPI_COMM_WORLD);
    };
    auto in_flight = [&] {
        if (!local_assigned.empty()) return true;
        for (const Rank& r : ranks)
            if (!r.lost && !r.assigned.empty()) return true;
        return false;
    };
    try {
        while (!pending.empty() || in_flight()) {
            if (job.stop_requested && job.stop_requested()) {
                report.stopped = true;
                break;
            }
            bool busy = false;
            int flag = 0;
            MPI_Status status;
            while (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status) ==
                       MPI_SUCCESS &&
                   flag) {
                busy = true;
                const std::string bytes = receive(status);
                Rank& from = ranks[size_t(status.MPI_SOURCE)];
                if (from.lost) continue;  // its chunk went to another: what it says is stale
                from.heard = Clock::now();
                if (status.MPI_TAG == kRequest) from.idle = true;
                if (status.MPI_TAG == kError)
                    throw InputError("", fmt::format("rank {}", status.MPI_SOURCE), bytes);
                if (status.MPI_TAG == kResult) {
                    std::string_view rest = bytes;
                    const ShareSet chunk = read_ranges(rest);
                    if (!(chunk == from.assigned)) throw std::runtime_error("farm: stray result");
                    job.collect(chunk, rest);
                    report.bytes_received += bytes.size();
                    ++report.chunks;
                    from.assigned = ShareSet{};
                    from.idle = true;
                }
            }
            if (std::optional<std::pair<ShareSet, std::string>> done = local.result()) {
                busy = true;
                job.collect(done->first, done->second);
                ++report.chunks;
                local_assigned = ShareSet{};
            }
            for (int r = 1; r < size_; ++r) {
                Rank& rank = ranks[size_t(r)];
                const double silent =
                    std::chrono::duration<double>(Clock::now() - rank.heard).count();
                if (!rank.lost && silent > options.heartbeat_timeout) {
                    rank.lost = true;
                    ++report.lost_ranks;
                    fmt::print(stderr, "farm: rank {} silent for {:.0f} s, lost{}\n", r, silent,
                               rank.assigned.empty() ? ""
                                                     : "; its shares " + rank.assigned.describe() +
                                                           " go to the others");
                    pending.insert(rank.assigned);
                    rank.assigned = ShareSet{};
                }
            }
            for (int r = 1; r < size_ && !pending.empty(); ++r) {
                Rank& rank = ranks[size_t(r)];
                if (rank.lost || !rank.idle) continue;
                rank.assigned = take_chunk(pending, workers, job.max_chunk);
                rank.idle = false;
                const std::string assignment = ranges_bytes(rank.assigned);
                if (MPI_Send(assignment.data(), int(assignment.size()), MPI_BYTE, r, kAssign,
                             MPI_COMM_WORLD) != MPI_SUCCESS) {
                    pending.insert(rank.assigned);
                    rank.assigned = ShareSet{};
                    rank.lost = true;
                    ++report.lost_ranks;
                }
                busy = true;
            }
            if (local_assigned.empty() && !pending.empty() && local.idle()) {
                local_assigned = take_chunk(pending, workers, job.max_chunk);
                local.start(local_assigned);
                busy = true;
            }
            if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    } catch (...) {
        finish();
        throw;
    }
    finish();
    return report;
}

void MpiFarm::work(const FarmJob& job) {
    std::atomic<bool> working{true};
    std::thread heartbeat([&] {
        while (working) {
            MPI_Send(nullptr, 0, MPI_BYTE, 0, kHeartbeat, MPI_COMM_WORLD);
            std::this_thread::sleep_for(kHeartbeatPeriod);
        }
    });
    MPI_Send(nullptr, 0, MPI_BYTE, 0, kRequest, MPI_COMM_WORLD);
    try {
        for (;;) {
            MPI_Status status;
            if (MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status) != MPI_SUCCESS) break;
            const std::string bytes = receive(status);
            if (status.MPI_TAG == kDone) break;
            std::string_view rest = bytes;
            const ShareSet chunk = read_ranges(rest);
            send(ranges_bytes(chunk) + job.render(chunk), 0, kResult);
        }
    } catch (const std::exception& e) {
        send(e.what(), 0, kError);
        MPI_Status status;
        MPI_Recv(nullptr, 0, MPI_BYTE, 0, kDone, MPI_COMM_WORLD, &status);
    }
    working = false;
    heartbeat.join();
}

}  // namespace glint
