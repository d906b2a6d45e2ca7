#pragma once

// Where ground truth exists (simulated logs): how far the SLAM trajectory is from it,
// as absolute trajectory error and as relation error over fixed time spans.

#include "io/stamped_pose.h"

namespace cairn::calib {

struct TruthMetrics {
  bool available = false;
  double ate_rmse_m = 0.0;
  double ate_heading_rmse_deg = 0.0;
  int relations = 0;
  double relation_translation_rmse_m = 0.0;
  double relation_heading_rmse_deg = 0.0;
};

TruthMetrics truthMetrics(const io::Trajectory& estimate, const io::Trajectory& ground_truth,
                          double relation_span_s = 5.0);

}  // namespace cairn::calib
