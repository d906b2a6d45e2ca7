#pragma once

#include "core/options.h"
#include "core/pose2.h"
#include "core/time.h"

namespace cairn::mapping {

// Cartographer's 2D defaults: 5 s, 0.2 m, 1 degree.
struct MotionFilterOptions {
  double max_time_s = 5.0;
  double max_distance_m = 0.2;
  double max_angle_deg = 1.0;
  template <class V> void visit(V& v) {
    v("max_time_s", max_time_s, options::AtLeast(0.0));
    v("max_distance_m", max_distance_m, options::AtLeast(0.0));
    v("max_angle_deg", max_angle_deg, options::Range(0.0, 180.0));
  }
};

// What a motion filter remembers, for saving and restoring it.
struct MotionFilterState {
  bool has_last = false;
  Utime last_utime = 0;
  Pose2 last_pose;
  int num_passed = 0;
  int num_total = 0;
};

// Passes a pose on when it moved, turned or aged enough since the last one passed.
class MotionFilter {
 public:
  explicit MotionFilter(const MotionFilterOptions& options) : options_(options) {}
  MotionFilter(const MotionFilterOptions& options, const MotionFilterState& state)
      : options_(options), has_last_(state.has_last), last_utime_(state.last_utime), last_pose_(state.last_pose),
        num_passed_(state.num_passed), num_total_(state.num_total) {}
  MotionFilterState state() const { return {has_last_, last_utime_, last_pose_, num_passed_, num_total_}; }

  // True when the pose is too close to the last passed one and should be dropped.
  bool isSimilar(Utime utime, const Pose2& T_local_base);
  int numPassed() const { return num_passed_; }
  int numTotal() const { return num_total_; }

 private:
  MotionFilterOptions options_;
  bool has_last_ = false;
  Utime last_utime_ = 0;
  Pose2 last_pose_;
  int num_passed_ = 0;
  int num_total_ = 0;
};

}  // namespace cairn::mapping
