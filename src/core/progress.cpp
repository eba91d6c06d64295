#include "core/progress.h"

#include <fmt/format.h>
#include <unistd.h>

namespace glint {

Progress::Progress(std::string label, Style style, std::FILE* out)
    : label_(std::move(label)),
      style_(style),
      out_(out),
      start_(std::chrono::steady_clock::now()) {}

Progress::Progress(std::function<void(double)> report)
    : style_(Style::kQuiet),
      out_(nullptr),
      start_(std::chrono::steady_clock::now()),
      report_(std::move(report)) {}

Progress::Style Progress::style_for(std::FILE* out, bool quiet) {
    if (quiet) return Style::kQuiet;
    return isatty(fileno(out)) ? Style::kBar : Style::kLines;
}

void Progress::update(int64_t done, int64_t total) {
    if (report_ && total > 0) report_(double(done) / double(total));
    if (style_ == Style::kQuiet || total <= 0) return;
    double fraction = double(done) / double(total);
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;

    if (style_ == Style::kLines) {
        int decile = int(fraction * 10.0);
        if (decile == last_decile_) return;
        last_decile_ = decile;
        fmt::print(out_, "{}: {:3d}%  {:.1f}s elapsed, ETA {:.1f}s\n", label_, decile * 10, elapsed,
                   eta);
    } else {
        int permille = int(fraction * 1000.0);
        if (permille == last_permille_) return;
        last_permille_ = permille;
        constexpr int kWidth = 40;
        int filled = int(fraction * kWidth);
        fmt::print(out_, "\r{} [{}{}] {:5.1f}%  ETA {:.1f}s ", label_, std::string(filled, '#'),
                   std::string(kWidth - filled, '.'), fraction * 100.0, eta);
    }
    std::fflush(out_);
}

void Progress::finish() {
    if (style_ == Style::kQuiet || finished_) return;
    finished_ = true;
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (style_ == Style::kBar) fmt::print(out_, "\n");
    fmt::print(out_, "{}: done in {:.2f}s\n", label_, elapsed);
}

}  // namespace glint
