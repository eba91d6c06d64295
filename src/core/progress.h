#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace glint {

// Render progress on stderr: a bar with ETA on a terminal, a line per ~10% otherwise (logs, CI),
// nothing when quiet.
class Progress {
  public:
    enum class Style { kBar, kLines, kQuiet };

    Progress(std::string label, Style style, std::FILE* out = stderr);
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
};

}  // namespace glint
