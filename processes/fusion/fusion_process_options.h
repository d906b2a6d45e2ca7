#pragma once

// Options of cairn-fusion: channels, output rates and frames, how IMU and GPS
// messages become observations, and the fusion library's own options.

#include <cmath>
#include <string>
#include <vector>

#include "core/options.h"
#include "fusion/fusion_options.h"

namespace cairn::fusion {

struct FusionChannels {
  std::string odom = "ODOM_WHEEL";
  std::string imu = "IMU";
  std::string gps = "GPS";
  std::string pose = "POSE_CORRECTION";
  std::string tf_static = "TF_STATIC";  // static_transform_t: the IMU's mounting yaw
  std::string pose_out = "POSE_ODOM";
  std::string estimate_out = "ODOM_ESTIMATE";
  std::string status_out = "FUSION_STATUS";
  template <class V> void visit(V& v) {
    v("odom", odom);
    v("imu", imu);
    v("gps", gps);
    v("pose", pose);
    v("tf_static", tf_static);
    v("pose_out", pose_out);
    v("estimate_out", estimate_out);
    v("status_out", status_out);
  }
};

struct ImuConversion {
  bool remove_gravity = true;  // with orientation: subtract gravity rotated into the IMU frame
  double gravity_mps2 = 9.80665;
  // How the IMU is mounted: the rotation R_base_imu as fixed-axis roll, pitch, yaw
  // (R = Rz(yaw) Ry(pitch) Rx(roll), ROS static_transform_publisher's yaw pitch roll).
  // Rates, accelerations and their covariances are rotated into base_link, and the
  // orientation becomes the base's (q_world_base = q_world_imu R_base_imu^T).
  std::vector<double> mount_rpy_rad{0.0, 0.0, 0.0};
  // A TF_STATIC static_transform_t whose child_frame_id is the IMU messages' frame_id
  // replaces the mount's yaw (the 2D message has no roll or pitch: those stay).
  bool mount_yaw_from_tf_static = true;
  // The gyro's calibration about the base's z axis (cairn-calibrate's gyro_bias_scale):
  // it reads scale * true yaw rate + bias, so the fused yaw rate is (reading - bias) / scale.
  double gyro_bias_radps = 0.0;
  double gyro_scale = 1.0;
  template <class V> void visit(V& v) {
    v("remove_gravity", remove_gravity);
    v("gravity_mps2", gravity_mps2, options::Range(0.0, 20.0));
    v("mount_rpy_rad", mount_rpy_rad, options::Size(3));
    v("mount_yaw_from_tf_static", mount_yaw_from_tf_static);
    v("gyro_bias_radps", gyro_bias_radps, options::Range(-1.0, 1.0));
    v("gyro_scale", gyro_scale, options::Range(0.5, 2.0));
  }
  bool isValid(std::string* error) const {
    for (double a : mount_rpy_rad) {
      if (!(std::abs(a) <= 7.0)) {
        *error = "mount_rpy_rad: angles must be finite and within [-7, 7] rad";
        return false;
      }
    }
    return true;
  }
};

struct GpsConversion {
  bool datum_from_first_fix = true;  // else the datum below
  double datum_latitude_deg = 0.0;
  double datum_longitude_deg = 0.0;
  double datum_altitude_m = 0.0;
  double enu_yaw_in_odom_rad = 0.0;  // rotation of the ENU axes in the odom frame
  // With datum_from_first_fix: where the ENU origin lies in the odom frame is the mean
  // of (estimate - fix) over this many first fixes, which are not fused. One fix alone
  // puts its own noise (metres) into every later correction.
  int datum_average_fixes = 10;
  template <class V> void visit(V& v) {
    v("datum_from_first_fix", datum_from_first_fix);
    v("datum_latitude_deg", datum_latitude_deg, options::Range(-90.0, 90.0));
    v("datum_longitude_deg", datum_longitude_deg, options::Range(-180.0, 180.0));
    v("datum_altitude_m", datum_altitude_m, options::Range(-1e4, 1e5));
    v("enu_yaw_in_odom_rad", enu_yaw_in_odom_rad, options::Range(-7.0, 7.0));
    v("datum_average_fixes", datum_average_fixes, options::Range(1, 10000));
  }
};

struct FusionProcessOptions {
  double publish_rate_hz = 50.0;
  std::string frame_id = "odom";
  std::string child_frame_id = "base_link";
  FusionChannels channels;
  ImuConversion imu;
  GpsConversion gps;
  FusionOptions fusion;
  template <class V> void visit(V& v) {
    v("publish_rate_hz", publish_rate_hz, options::Range(0.1, 1000.0));
    v("frame_id", frame_id);
    v("child_frame_id", child_frame_id);
    v("channels", channels);
    v("imu", imu);
    v("gps", gps);
    v("fusion", fusion);
  }
};

}  // namespace cairn::fusion
