#pragma once

#include <tbb/global_control.h>

#include <cstddef>
#include <optional>

namespace glint {

// The one thread setting: at most `threads` worker threads (0: all cores) for every parallel
// loop while it lives. The command line makes one; nothing below app/ takes a thread count,
// since no image depends on it.
class ThreadLimit {
  public:
    explicit ThreadLimit(int threads) {
        if (threads > 0)
            limit_.emplace(tbb::global_control::max_allowed_parallelism, size_t(threads));
    }

  private:
    std::optional<tbb::global_control> limit_;
};

}  // namespace glint
