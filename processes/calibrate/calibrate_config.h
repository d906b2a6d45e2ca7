#pragma once

// CONFIG_DIR/calibrate.yaml: where the calibrator finds its inputs in the log, and how
// it runs the loop. The declared model comes from CONFIG_DIR/odometry.yaml (wheels) and
// CONFIG_DIR/mapper.yaml (the lidar mount and the SLAM the stack ran).

#include <string>

#include "calib/calibrator.h"
#include "core/options.h"

namespace cairn::calibrate {

struct ChannelOptions {
  std::string ticks = "WHEEL_TICKS";
  std::string imu = "IMU";
  std::string ground_truth = "GROUND_TRUTH";
  std::string wheel_source = "auto";  // ticks, odometry, or auto (ticks when the log has them)
  template <class V> void visit(V& v) {
    v("ticks", ticks);
    v("imu", imu);
    v("ground_truth", ground_truth);
    v("wheel_source", wheel_source, options::OneOf{"ticks", "odometry", "auto"});
  }
};

struct CalibrateConfig {
  ChannelOptions channels;
  int max_passes = 3;  // SLAM runs; the loop ends earlier when a pass finds what the one before found
  calib::CalibrationOptions calibration;
  template <class V> void visit(V& v) {
    v("channels", channels);
    v("max_passes", max_passes, options::Range(1, 10));
    v("calibration", calibration);
  }
};

}  // namespace cairn::calibrate
