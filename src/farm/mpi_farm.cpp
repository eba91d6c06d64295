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

// What crosses the network: requests, chunks (share ranges), results, heartbeats, errors and the
// end. A result is announced (kReady: the chunk's ranges and the result's size) and sent only
// when rank 0 asks for it (kSend), so a large message never waits on a rank 0 that has moved
// on — a rank dropped as lost but only slow is told kDone instead, and ends.
enum Tag : int { kRequest = 1, kAssign, kReady, kSend, kResult, kHeartbeat, kError, kDone };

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

// The result `size` bytes long that rank `from` sends now; nullopt when it stays silent for
// `timeout` seconds (it died between announcing and sending).
std::optional<std::string> receive_result(int from, uint64_t size, double timeout) {
    if (size > uint64_t(INT_MAX)) throw std::runtime_error("farm: a result over 2 GiB");
    std::string bytes(size_t(size), '\0');
    MPI_Request request;
    MPI_Irecv(bytes.data(), int(size), MPI_BYTE, from, kResult, MPI_COMM_WORLD, &request);
    const auto start = Clock::now();
    for (;;) {
        int done = 0;
        if (MPI_Test(&request, &done, MPI_STATUS_IGNORE) != MPI_SUCCESS) break;
        if (done) return bytes;
        if (std::chrono::duration<double>(Clock::now() - start).count() > timeout) break;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    MPI_Cancel(&request);
    MPI_Request_free(&request);
    return std::nullopt;
}

// A message from `from` within `timeout` seconds.
bool probe_within(int from, double timeout, MPI_Status& status) {
    const auto start = Clock::now();
    for (;;) {
        int flag = 0;
        if (MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status) != MPI_SUCCESS)
            return false;
        if (flag) return true;
        if (std::chrono::duration<double>(Clock::now() - start).count() > timeout) return false;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
}

struct Rank {
    // Silence counts only once a rank has spoken: before, it is loading the scene (which may
    // take longer on a slow node than the timeout) and holds nothing.
    bool spoken = false;
    bool lost = false;
    bool idle = false;
    ShareSet assigned;
    Clock::time_point assigned_at, heard = Clock::now();
};

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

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

void MpiFarm::abort(int status) {
    MPI_Abort(MPI_COMM_WORLD, status);
    std::exit(status);  // MPI_Abort does not return; this says so to the compiler
}

FarmReport MpiFarm::run(const FarmJob& job, const FarmOptions& options) {
    if (rank_ == 0) return coordinate(job, options);
    work(job, options.heartbeat_timeout);
    return {};
}

FarmReport MpiFarm::coordinate(const FarmJob& job, const FarmOptions& options) {
    FarmReport report;
    report.ranks = size_;
    ShareSet pending = job.todo;
    std::vector<Rank> ranks(static_cast<size_t>(size_));
    LocalWorker local(job.render);
    ShareSet local_assigned;
    Clock::time_point local_assigned_at;
    ChunkCosts costs;
    const int workers = size_;
    const uint64_t total = job.todo.count();
    // Lost ranks too: one that was only slow or stopped (SIGSTOP) ends when it wakes, instead of
    // holding every rank in MPI_Finalize. A zero-byte message is sent eagerly: it completes
    // whether or not the rank is alive, and leaves no request for MPI_Finalize to wait on.
    auto finish = [&] {
        for (int r = 1; r < size_; ++r) MPI_Send(nullptr, 0, MPI_BYTE, r, kDone, MPI_COMM_WORLD);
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
                if (from.lost) {  // its chunk went to another: what it says is stale
                    if (status.MPI_TAG == kReady || status.MPI_TAG == kRequest)
                        MPI_Send(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, kDone, MPI_COMM_WORLD);
                    continue;
                }
                from.heard = Clock::now();
                from.spoken = true;
                if (status.MPI_TAG == kRequest) from.idle = true;
                if (status.MPI_TAG == kError)
                    throw InputError("", fmt::format("rank {}", status.MPI_SOURCE), bytes);
                if (status.MPI_TAG == kReady) {
                    std::string_view rest = bytes;
                    const ShareSet chunk = read_ranges(rest);
                    uint64_t size = 0;
                    if (rest.size() != sizeof size || !(chunk == from.assigned))
                        throw std::runtime_error("farm: a stray result");
                    std::memcpy(&size, rest.data(), sizeof size);
                    const double rendered = seconds_since(from.assigned_at);
                    const Clock::time_point collecting = Clock::now();
                    MPI_Send(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, kSend, MPI_COMM_WORLD);
                    std::optional<std::string> result =
                        receive_result(status.MPI_SOURCE, size, options.heartbeat_timeout);
                    if (!result) continue;  // the silence check below drops it
                    job.collect(chunk, *result);
                    costs.learn(rendered / double(chunk.count()), seconds_since(collecting));
                    report.bytes_received += result->size();
                    ++report.chunks;
                    from.assigned = ShareSet{};
                    from.idle = true;
                    from.heard = Clock::now();
                }
            }
            if (std::optional<std::pair<ShareSet, std::string>> done = local.result()) {
                busy = true;
                const double rendered = seconds_since(local_assigned_at);
                const Clock::time_point collecting = Clock::now();
                job.collect(done->first, done->second);
                costs.learn(rendered / double(done->first.count()), seconds_since(collecting));
                ++report.chunks;
                local_assigned = ShareSet{};
            }
            for (int r = 1; r < size_; ++r) {
                Rank& rank = ranks[size_t(r)];
                const double silent = seconds_since(rank.heard);
                if (rank.spoken && !rank.lost && silent > options.heartbeat_timeout) {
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
                rank.assigned =
                    take_chunk(pending, workers, job.max_chunk, costs.min_chunk(workers, total));
                rank.assigned_at = Clock::now();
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
                local_assigned =
                    take_chunk(pending, workers, job.max_chunk, costs.min_chunk(workers, total));
                local_assigned_at = Clock::now();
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

void MpiFarm::work(const FarmJob& job, double timeout) {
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
            const std::string result = job.render(chunk);
            const uint64_t size = result.size();
            send(ranges_bytes(chunk) + std::string(reinterpret_cast<const char*>(&size), 8), 0,
                 kReady);
            // Rank 0 answers at once; no answer within the timeout means it has dropped this
            // rank (it was stopped) and ended the job.
            MPI_Status reply;
            if (!probe_within(0, timeout, reply)) break;
            receive(reply);
            if (reply.MPI_TAG != kSend) break;  // kDone: dropped as lost, or the job ended
            send(result, 0, kResult);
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
