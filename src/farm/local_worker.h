#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "film/share_set.h"

namespace glint {

// Rank 0's own worker: a thread that renders one chunk at a time beside the coordinator, so a
// farm of R processes has R workers (and a one-process farm still renders).
class LocalWorker {
  public:
    using Render = std::function<std::string(const ShareSet&)>;

    explicit LocalWorker(Render render) : render_(std::move(render)), thread_([this] { loop(); }) {}
    ~LocalWorker() {
        {
            std::lock_guard lock(mutex_);
            quit_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    LocalWorker(const LocalWorker&) = delete;
    LocalWorker& operator=(const LocalWorker&) = delete;

    bool idle() {
        std::lock_guard lock(mutex_);
        return !task_ && !result_;
    }
    void start(const ShareSet& chunk) {
        {
            std::lock_guard lock(mutex_);
            task_ = chunk;
        }
        wake_.notify_all();
    }
    // The finished chunk and its bytes, once; rethrows what the render threw.
    std::optional<std::pair<ShareSet, std::string>> result() {
        std::lock_guard lock(mutex_);
        if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
        return std::exchange(result_, std::nullopt);
    }

  private:
    void loop() {
        std::unique_lock lock(mutex_);
        for (;;) {
            wake_.wait(lock, [this] { return quit_ || task_; });
            if (quit_) return;
            const ShareSet chunk = *task_;
            lock.unlock();
            std::string bytes;
            std::exception_ptr error;
            try {
                bytes = render_(chunk);
            } catch (...) {
                error = std::current_exception();
            }
            lock.lock();
            task_.reset();
            if (error)
                error_ = error;
            else
                result_.emplace(chunk, std::move(bytes));
        }
    }

    Render render_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<ShareSet> task_;
    std::optional<std::pair<ShareSet, std::string>> result_;
    std::exception_ptr error_;
    bool quit_ = false;
    std::thread thread_;
};

}  // namespace glint
