#pragma once

// Every deviation of the simulated robot from its declared (nominal) model. The
// stack's configs declare the nominal model; a simulation whose effects differ from
// identity produces data with an effect the stack does not know about.

#include <string>
#include <vector>

#include "core/options.h"

namespace cairn::sim {

// Longitudinal wheel slip inside an axis-aligned box of the world.
struct SlipRegion {
  std::string name;
  std::vector<double> box_xyxy_m{0, 0, 0, 0};  // x_min, y_min, x_max, y_max
  double slip_ratio = 0.0;                      // ground speed = wheel speed * (1 - slip_ratio)
  template <class V> void visit(V& v) {
    v("name", name);
    v("box_xyxy_m", box_xyxy_m, options::Size(4));
    v("slip_ratio", slip_ratio, options::Range(0.0, 0.95));
  }
  bool contains(double x, double y) const {
    return x >= box_xyxy_m[0] && y >= box_xyxy_m[1] && x <= box_xyxy_m[2] && y <= box_xyxy_m[3];
  }
};

struct EffectsOptions {
  // Kinematics: true = nominal * scale.
  double wheel_radius_scale_left = 1.0;
  double wheel_radius_scale_right = 1.0;
  double track_width_scale = 1.0;
  double pwm_gain_scale = 1.0;  // tracked base: true speed per PWM unit
  std::vector<SlipRegion> slip_regions;
  // Lidar: true mount = declared mount * offset; measured = true * scale + bias.
  options::XyYaw lidar_mount_offset_xyyaw{0.0, 0.0, 0.0};
  bool motion_distortion = true;  // beams captured over the sweep (false: all at once)
  // > 0: the beams are captured one after another, first to last, over this many seconds,
  // but the published scan carries no beam times (all zero), as a driver that does not
  // report them (the Mines .dat log). Overrides motion_distortion's timing.
  double unstamped_sweep_s = 0.0;
  double range_scale = 1.0;
  double range_bias_m = 0.0;
  // Stamps: message utime = capture time + latency.
  double lidar_latency_s = 0.0;
  double odom_latency_s = 0.0;
  double imu_latency_s = 0.0;
  // IMU: gyro = true * scale + bias(t); bias(t) walks with the given density.
  double gyro_scale = 1.0;
  double gyro_bias_radps = 0.0;
  double gyro_bias_walk_radps_per_sqrt_s = 0.0;
  double accel_bias_mps2 = 0.0;

  template <class V> void visit(V& v) {
    v("wheel_radius_scale_left", wheel_radius_scale_left, options::Range(0.5, 1.5));
    v("wheel_radius_scale_right", wheel_radius_scale_right, options::Range(0.5, 1.5));
    v("track_width_scale", track_width_scale, options::Range(0.5, 2.0));
    v("pwm_gain_scale", pwm_gain_scale, options::Range(0.5, 1.5));
    v("slip_regions", slip_regions);
    v("lidar_mount_offset_xyyaw", lidar_mount_offset_xyyaw);
    v("motion_distortion", motion_distortion);
    v("unstamped_sweep_s", unstamped_sweep_s, options::Range(0.0, 1.0));
    v("range_scale", range_scale, options::Range(0.5, 1.5));
    v("range_bias_m", range_bias_m, options::Range(-1.0, 1.0));
    v("lidar_latency_s", lidar_latency_s, options::Range(0.0, 1.0));
    v("odom_latency_s", odom_latency_s, options::Range(0.0, 1.0));
    v("imu_latency_s", imu_latency_s, options::Range(0.0, 1.0));
    v("gyro_scale", gyro_scale, options::Range(0.5, 1.5));
    v("gyro_bias_radps", gyro_bias_radps, options::Range(-1.0, 1.0));
    v("gyro_bias_walk_radps_per_sqrt_s", gyro_bias_walk_radps_per_sqrt_s, options::Range(0.0, 0.1));
    v("accel_bias_mps2", accel_bias_mps2, options::Range(-5.0, 5.0));
  }

  double slipAt(double x, double y) const {
    for (const auto& region : slip_regions) {
      if (region.contains(x, y)) return region.slip_ratio;
    }
    return 0.0;
  }
};

}  // namespace cairn::sim
