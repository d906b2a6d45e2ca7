#pragma once

// Options of the fusion library: the filter and, per input, what it fuses and how far
// it is trusted. Vectors of eight follow the Observable order x, y, yaw, vx, vy,
// yaw_rate, ax, ay; state vectors follow x, y, yaw, vx, vy, yaw_rate, ax, gyro_bias.

#include <string>
#include <vector>

#include "core/options.h"
#include "fusion/adaptive_ukf.h"
#include "fusion/unscented_transform.h"

namespace cairn::fusion {

struct FilterOptions {
  std::string type = "ekf";  // ekf | ukf | aukf
  std::vector<double> process_noise_density{0, 0, 0, 0.1, 0.1, 0.2, 0.5, 1e-6};  // variance per second
  std::vector<double> initial_state{0, 0, 0, 0, 0, 0, 0, 0};
  std::vector<double> initial_variance{1e-6, 1e-6, 1e-6, 1.0, 1.0, 1.0, 1.0, 1e-4};
  SigmaPointOptions sigma_points;
  AdaptiveOptions adaptive;
  template <class V> void visit(V& v) {
    v("type", type, options::OneOf{"ekf", "ukf", "aukf"});
    v("process_noise_density", process_noise_density, options::Size(8));
    v("initial_state", initial_state, options::Size(8));
    v("initial_variance", initial_variance, options::Size(8));
    v("sigma_points", sigma_points);
    v("adaptive", adaptive);
  }
  bool isValid(std::string* error) const;
};

struct InputOptions {
  bool enabled = true;
  std::vector<bool> fuse{false, false, false, false, false, false, false, false};
  // Variances from the message where it gives them (> 0); else, or always when false,
  // the configured ones.
  bool use_message_covariance = true;
  std::vector<double> variances{1, 1, 1, 1, 1, 1, 1, 1};
  double mahalanobis_threshold = 0.0;  // reject beyond this many sigmas; 0 disables the gate
  double max_delay_s = 0.2;            // older than this behind the newest input: dropped
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("fuse", fuse, options::Size(8));
    v("use_message_covariance", use_message_covariance);
    v("variances", variances, options::Size(8));
    v("mahalanobis_threshold", mahalanobis_threshold, options::Range(0.0, 1e6));
    v("max_delay_s", max_delay_s, options::Range(0.0, 10.0));
  }
  bool isValid(std::string* error) const;
};

struct FusionOptions {
  FilterOptions filter;
  double history_s = 0.5;             // how far back late inputs are re-filtered
  double max_gap_s = 2.0;             // a longer silence resets velocities, keeps the pose
  double clock_jump_reset_s = 10.0;   // an input this far in the past restarts the filter
  InputOptions odom, imu, gps, pose;
  template <class V> void visit(V& v) {
    v("filter", filter);
    v("history_s", history_s, options::Range(0.0, 10.0));
    v("max_gap_s", max_gap_s, options::Range(0.01, 3600.0));
    v("clock_jump_reset_s", clock_jump_reset_s, options::Range(0.0, 1e6));
    v("odom", odom);
    v("imu", imu);
    v("gps", gps);
    v("pose", pose);
  }
};

}  // namespace cairn::fusion
