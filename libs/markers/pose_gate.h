#pragma once

// Keeps a localizer's output from jumping: a pose further from the last accepted one
// than the robot could have moved (speed x elapsed time + a margin) is rejected, unless
// `reacquire_after` poses in a row agree with each other, which means the robot was
// really moved (kidnapped) and the gate follows.

#include <optional>

#include "core/options.h"
#include "core/pose2.h"
#include "core/time.h"

namespace cairn::markers {

struct PoseGateOptions {
  double max_speed_mps = 1.0;
  double max_turn_rate_radps = 4.0;
  double margin_m = 0.05;
  double margin_rad = 0.2;
  int reacquire_after = 3;
  template <class V> void visit(V& v) {
    v("max_speed_mps", max_speed_mps, options::Range(0.0, 100.0));
    v("max_turn_rate_radps", max_turn_rate_radps, options::Range(0.0, 100.0));
    v("margin_m", margin_m, options::Range(0.0, 100.0));
    v("margin_rad", margin_rad, options::Range(0.0, 7.0));
    v("reacquire_after", reacquire_after, options::Range(1, 1000));
  }
};

class PoseGate {
 public:
  explicit PoseGate(PoseGateOptions options) : options_(options) {}
  // True when `pose` at `utime` is accepted.
  bool accept(Utime utime, const Pose2& pose);
  int64_t rejected() const { return rejected_; }

 private:
  bool near(const Pose2& a, Utime ta, const Pose2& b, Utime tb) const;

  PoseGateOptions options_;
  std::optional<Pose2> last_;
  Utime last_utime_ = 0;
  std::optional<Pose2> candidate_;
  Utime candidate_utime_ = 0;
  int candidate_count_ = 0;
  int64_t rejected_ = 0;
};

}  // namespace cairn::markers
