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

// What the stack ran with beyond odometry.yaml and mapper.yaml, for the config patch.
struct StackOptions {
  double lidar_latency_correction_s = 0.0;  // cairn-lidar-driver's driver.latency_correction_s
  double lidar_range_scale = 1.0;           // and its revolution.range_scale and range_bias_m
  double lidar_range_bias_m = 0.0;
  template <class V> void visit(V& v) {
    v("lidar_latency_correction_s", lidar_latency_correction_s, options::Range(-1.0, 10.0));
    v("lidar_range_scale", lidar_range_scale, options::Range(0.5, 2.0));
    v("lidar_range_bias_m", lidar_range_bias_m, options::Range(-1.0, 1.0));
  }
};

struct CalibrateConfig {
  ChannelOptions channels;
  StackOptions stack;
  int max_passes = 3;  // SLAM runs; the loop ends earlier when a pass finds what the one before found
  // The reference SLAM runs on sweeps de-skewed to their mid-sweep instant with the
  // odometry of the model under test (calib/deskew.h); false: the sweeps as recorded.
  bool deskew_scans = true;
  calib::CalibrationOptions calibration;
  template <class V> void visit(V& v) {
    v("channels", channels);
    v("stack", stack);
    v("max_passes", max_passes, options::Range(1, 10));
    v("deskew_scans", deskew_scans);
    v("calibration", calibration);
  }
};

}  // namespace cairn::calibrate
