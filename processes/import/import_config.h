#pragma once

// --config mount.yaml: the lidar mounting, when the recording's own is missing or wrong.
//
//   lidar:
//     x_m: 0.145
//     y_m: 0.0
//     yaw_rad: 0.0

#include <optional>

#include "core/options.h"
#include "core/pose2.h"

namespace cairn::import {

struct LidarMountOptions {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  template <class V> void visit(V& v) {
    v("x_m", x_m, options::Range(-100.0, 100.0));
    v("y_m", y_m, options::Range(-100.0, 100.0));
    v("yaw_rad", yaw_rad, options::Range(-7.0, 7.0));
  }
};

struct ImportConfig {
  LidarMountOptions lidar;
  template <class V> void visit(V& v) { v("lidar", lidar); }
};

// What every importer gets: the mount from --config if one was given.
struct ImportSettings {
  std::optional<Pose2> T_base_laser;
};

}  // namespace cairn::import
