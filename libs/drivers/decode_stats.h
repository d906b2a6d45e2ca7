#pragma once

// What a streaming decoder saw on a byte stream. "Bad frames" is what a driver reports
// in its status: frames that failed their checksum or check bits, plus runs of bytes
// skipped while hunting for the next frame start (one per run, however long).

#include <cstdint>

namespace cairn::drivers {

struct DecodeStats {
  int64_t frames = 0;           // good frames decoded
  int64_t checksum_errors = 0;  // frames whose checksum or check bits failed
  int64_t garbage_runs = 0;     // runs of bytes skipped while resynchronising
  int64_t garbage_bytes = 0;
  int64_t badFrames() const { return checksum_errors + garbage_runs; }
};

// Counts a skipped byte, opening a new garbage run when the previous byte was good.
class GarbageCounter {
 public:
  void skip(DecodeStats& stats) {
    ++stats.garbage_bytes;
    if (!in_run_) ++stats.garbage_runs;
    in_run_ = true;
  }
  void good() { in_run_ = false; }
  // After a checksum failure: the bytes skipped next belong to that counted frame.
  void absorb() { in_run_ = true; }

 private:
  bool in_run_ = false;
};

}  // namespace cairn::drivers
