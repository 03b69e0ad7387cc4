// SPDX-License-Identifier: Apache-2.0
#include "progress_line.h"

#include <unistd.h>

#include <cstdio>

#include "igmpc/logging.h"

namespace igmpc::cli {

std::string durationText(double seconds) {
  char text[32];
  if (seconds < 10.0) {
    std::snprintf(text, sizeof(text), "%.3g s", seconds);
  } else if (seconds < 60.0) {
    std::snprintf(text, sizeof(text), "%.1f s", seconds);
  } else if (seconds < 3600.0) {
    const int whole = static_cast<int>(seconds);
    std::snprintf(text, sizeof(text), "%dm%02ds", whole / 60, whole % 60);
  } else {
    const int minutes = static_cast<int>(seconds / 60.0);
    std::snprintf(text, sizeof(text), "%dh%02dm", minutes / 60, minutes % 60);
  }
  return text;
}

ProgressLine::ProgressLine(std::string label, std::string unit, LogEvery log_every)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      log_every_(log_every),
      terminal_(::isatty(STDERR_FILENO) == 1),
      enabled_(log()->should_log(spdlog::level::info)),
      start_(std::chrono::steady_clock::now()) {}

void ProgressLine::operator()(int done, int total) {
  if (!enabled_ || total <= 0) return;
  if (already_ < 0) already_ = done - 1;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const int done_here = done - already_;
  const double eta = done_here > 0 ? elapsed * (total - done) / done_here : 0.0;
  char counts[96];
  std::snprintf(counts, sizeof(counts), "%s %d/%d (%d%%)", unit_.c_str(), done, total,
                static_cast<int>(100.0 * done / total));
  const std::string line =
      label_ + ": " + counts + ", elapsed " + durationText(elapsed) + ", ETA " + durationText(eta);
  if (terminal_) {
    if (done < total && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    std::fprintf(stderr, "\r\033[K%s%s", line.c_str(), done == total ? "\n" : "");
    std::fflush(stderr);
    return;
  }
  const int tenth = 10 * done / total;
  if (tenth > last_tenth_ || log_every_ == LogEvery::kItem) {
    last_tenth_ = tenth;
    log()->info("{}", line);
  }
}

}  // namespace igmpc::cli
