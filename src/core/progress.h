#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace glint {

// Render progress on stderr: a bar with ETA on a terminal, a line per ~10% otherwise (logs, CI),
// nothing when quiet; or to a function (the library's progress callback).
class Progress {
  public:
    enum class Style { kBar, kLines, kQuiet };

    Progress(std::string label, Style style, std::FILE* out = stderr);
    // Tells `report` the share done, in [0, 1], at every update (the caller knows the end).
    explicit Progress(std::function<void(double)> report);
    static Style style_for(std::FILE* out, bool quiet);

    void update(int64_t done, int64_t total);
    void finish();

  private:
    std::string label_;
    Style style_;
    std::FILE* out_;
    std::chrono::steady_clock::time_point start_;
    int last_decile_ = 0;  // 0% is not worth a line
    int last_permille_ = -1;
    bool finished_ = false;
    std::function<void(double)> report_;
};

}  // namespace glint
