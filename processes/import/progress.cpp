#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace cairn::import {

Progress::Progress(int64_t total_bytes)
    : total_bytes_(std::max<int64_t>(total_bytes, 1)),
      enabled_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void Progress::update(int64_t bytes_done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(bytes_done);
}

void Progress::finish() {
  if (!enabled_) return;
  draw(total_bytes_);
  std::fputc('\n', stderr);
}

void Progress::draw(int64_t bytes_done) {
  constexpr int kWidth = 40;
  const double fraction = std::clamp(static_cast<double>(bytes_done) / static_cast<double>(total_bytes_), 0.0, 1.0);
  const int filled = static_cast<int>(fraction * kWidth);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double mb_per_s = seconds > 0 ? static_cast<double>(bytes_done) / 1e6 / seconds : 0.0;
  std::fprintf(stderr, "\r[%.*s%*s] %3.0f%% %6.1f MB/s", filled, "########################################",
               kWidth - filled, "", fraction * 100.0, mb_per_s);
  std::fflush(stderr);
}

}  // namespace cairn::import
