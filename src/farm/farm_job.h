#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "film/share_set.h"

namespace glint {

// A job as a farm sees it: shares to hand out, a way to render some of them to bytes (on any
// rank), and what rank 0 does with those bytes. It knows nothing of images: a render's shares
// come back as films, a walk's as frames.
struct FarmJob {
    ShareSet todo;  // the shares still to render (a resumed job lacks the finished ones)
    // Shares per chunk at most; chunks shrink towards the end (guided: what is left over twice
    // the workers), so fast workers take more and the last chunks end together.
    uint32_t max_chunk = 1u << 30;
    std::function<std::string(const ShareSet& chunk)> render;
    // On rank 0, for every finished chunk, in whatever order they finish.
    std::function<void(const ShareSet& chunk, std::string_view bytes)> collect;
    // On rank 0, asked often; true stops the job (the chunks in flight are dropped).
    std::function<bool()> stop_requested;
};

struct FarmOptions {
    // Seconds of silence after which a rank counts as lost (said on stderr, even when quiet:
    // the job goes on with fewer ranks).
    double heartbeat_timeout = 30.0;
};

struct FarmReport {
    int ranks = 1;
    int lost_ranks = 0;
    bool stopped = false;         // by stop_requested
    uint64_t chunks = 0;          // rendered and collected
    uint64_t bytes_received = 0;  // by rank 0 from the others
};

}  // namespace glint
