#pragma once

// A one-line progress bar on stderr, drawn only when stderr is a terminal.

#include <chrono>
#include <cstdint>

namespace cairn::import {

class Progress {
 public:
  explicit Progress(int64_t total_bytes);
  void update(int64_t bytes_done);
  void finish();

 private:
  void draw(int64_t bytes_done);

  int64_t total_bytes_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace cairn::import
