#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/options.h"
#include "core/pose2.h"
#include "imu_yaw_prior.h"
#include "sensors/scan_preprocessing.h"
#include "slam/mapper_factory.h"

namespace cairn::mapper {

// lidar_mount_xyyaw: x, y, yaw, or none (empty: the mount comes from TF_STATIC).
struct EmptyOrXyYaw {
  std::optional<std::string> check(const std::vector<double>& value) const {
    if (value.empty() || value.size() == 3) return std::nullopt;
    return "expected [] (the mount from TF_STATIC) or [x, y, yaw], got " + std::to_string(value.size()) + " elements";
  }
};

struct ProcessOptions {
  std::string scan_channel = "LIDAR_SCAN";
  std::string odometry_channel = "ODOM_WHEEL";
  // The motion prior's message type: the wheels' wheel_odometry_t (ODOM_WHEEL), or fusion's
  // odometry_estimate_t (ODOM_ESTIMATE) or pose2_stamped_t (POSE_ODOM), both in the odom frame.
  std::string odometry_type = "wheel_odometry_t";
  // T_base_laser. Empty (the default): the static_transform_t on tf_static_channel whose parent
  // is base_link and whose child is the scans' frame_id (or the only base_link child there is),
  // as cairn-import writes it; scans before it arrives are dropped and counted, and an offline
  // run that never gets one fails. Set: this mount, whatever TF_STATIC says (a disagreeing
  // TF_STATIC is warned about). lidar_mount.h.
  std::vector<double> lidar_mount_xyyaw;
  std::string tf_static_channel = "TF_STATIC";
  double map_period_s = 2.0;           // MAP rendering and publishing (live: wall time)
  // Offline, MAP and TRAJECTORY go into the output log at most every this many seconds of log
  // time (each grows with the map: at map_period_s the log outgrows its input many times over);
  // the final map and trajectory always.
  double offline_output_period_s = 60.0;
  double map_resolution_m = 0.05;
  double trajectory_period_s = 2.0;    // TRAJECTORY publishing
  bool background_when_offline = false;  // false: deterministic offline runs
  double odometry_wait_s = 0.5;  // a scan waits this long (in scan time) for odometry covering its stamp
  // The de-skew of sweeps with per-beam stamps (libs/sensors deskewScan, the same as
  // cairn-feature-extractor's): each sweep waits for odometry covering its last beam (or
  // odometry_wait_s), and every beam is moved to the laser pose at the scan stamp. Sweeps whose
  // time offsets are all zero (the imported Kuemmerle logs, SCAN_FILTERED, cairn-calibrate's
  // de-skewed logs) pass unchanged.
  sensors::DeskewOptions deskew;
  // The IMU's yaw rate as the rotation of the motion prior (imu_yaw_prior.h), off by default.
  ImuYawPriorOptions imu_yaw_prior;
  // The configured mount; nullopt when the config leaves it to TF_STATIC.
  std::optional<Pose2> declaredMount() const {
    const auto& m = lidar_mount_xyyaw;
    if (m.size() != 3) return std::nullopt;
    return Pose2(m[0], m[1], m[2]);
  }
  template <class V> void visit(V& v) {
    v("scan_channel", scan_channel);
    v("odometry_channel", odometry_channel);
    v("odometry_type", odometry_type, options::OneOf{"wheel_odometry_t", "odometry_estimate_t", "pose2_stamped_t"});
    v("lidar_mount_xyyaw", lidar_mount_xyyaw, EmptyOrXyYaw{});
    v("tf_static_channel", tf_static_channel);
    v("map_period_s", map_period_s, options::Range(0.1, 3600.0));
    v("offline_output_period_s", offline_output_period_s, options::Range(0.1, 1e6));
    v("map_resolution_m", map_resolution_m, options::Range(0.01, 1.0));
    v("trajectory_period_s", trajectory_period_s, options::Range(0.1, 3600.0));
    v("background_when_offline", background_when_offline);
    v("odometry_wait_s", odometry_wait_s, options::Range(0.0, 5.0));
    v("deskew", deskew);
    v("imu_yaw_prior", imu_yaw_prior);
  }
};

// A mapper config: the algorithm and its keys (slam/mapper_factory.h) plus this process's.
struct MapperProcessOptions {
  slam::MapperOptions slam;
  ProcessOptions process;
  template <class V> void visit(V& v) {
    slam.visit(v);
    v("process", process);
  }
};

}  // namespace cairn::mapper
