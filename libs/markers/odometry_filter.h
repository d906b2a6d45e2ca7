#pragma once

// Marker poses fused with odometry: an EKF over the robot's pose in the field (map)
// frame that moves with every odometry increment and is corrected by every marker pose,
// so the pose stays continuous between marker sightings. A marker pose whose innovation
// fails a chi-square gate is rejected (a bad detection makes no jump); when several
// rejected poses in a row agree with each other on where the odometry frame is, the
// robot was really moved (or the filter was wrong) and the filter restarts from them.
// The first pose also waits for that agreement.

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "core/options.h"
#include "core/pose2.h"

namespace cairn::markers {

struct OdometryFilterOptions {
  // Odometry error growth: position sigma^2 per metre driven, yaw sigma^2 per metre and per radian turned.
  double sigma_xy_per_sqrt_m = 0.02;
  double sigma_yaw_per_sqrt_m = 0.02;
  double sigma_yaw_per_sqrt_rad = 0.03;
  // Floors on a marker pose's covariance (the planar fit's is optimistic on unmodelled effects).
  double min_marker_sigma_xy_m = 0.002;
  double min_marker_sigma_yaw_rad = 0.004;
  double gate_chi2 = 16.27;  // 3 degrees of freedom, 99.9 %
  int agree_before_reset = 3;  // rejected poses in a row that agree: restart from them (also the first pose)
  double agree_distance_m = 0.05;
  double agree_yaw_rad = 0.1;
  template <class V> void visit(V& v) {
    v("sigma_xy_per_sqrt_m", sigma_xy_per_sqrt_m, options::Range(0.0, 10.0));
    v("sigma_yaw_per_sqrt_m", sigma_yaw_per_sqrt_m, options::Range(0.0, 10.0));
    v("sigma_yaw_per_sqrt_rad", sigma_yaw_per_sqrt_rad, options::Range(0.0, 10.0));
    v("min_marker_sigma_xy_m", min_marker_sigma_xy_m, options::Range(1e-6, 10.0));
    v("min_marker_sigma_yaw_rad", min_marker_sigma_yaw_rad, options::Range(1e-6, 10.0));
    v("gate_chi2", gate_chi2, options::Range(0.1, 1e6));
    v("agree_before_reset", agree_before_reset, options::Range(1, 1000));
    v("agree_distance_m", agree_distance_m, options::Range(0.0, 100.0));
    v("agree_yaw_rad", agree_yaw_rad, options::Range(0.0, 7.0));
  }
};

class OdometryFilter {
 public:
  enum class Update { kCorrected, kRejected, kStarted, kWaiting };

  explicit OdometryFilter(OdometryFilterOptions options) : options_(options) {}

  // Odometry pose at the newest stamp: the estimate moves by the increment since the
  // previous one. False (ignored) when not finite.
  bool addOdometry(const Pose2& T_odom_base);
  // A marker pose of the robot taken when odometry read T_odom_base_then (the image's
  // stamp), with its covariance. False (ignored) when not finite.
  bool addMarkerPose(const Pose2& T_map_base_then, const Eigen::Matrix3d& covariance, const Pose2& T_odom_base_then,
                     Update* update);
  // Restarts from a given pose (an operator's initial pose) at the newest odometry.
  bool reset(const Pose2& T_map_base, const Eigen::Matrix3d& covariance);

  bool valid() const { return valid_; }
  Pose2 T_map_base() const { return x_; }
  Eigen::Matrix3d covariance() const { return P_; }
  // map -> odom, so that T_map_base = T_map_odom * T_odom_base.
  Pose2 T_map_odom() const { return x_ * odom_->inverse(); }
  int64_t corrections() const { return corrections_; }
  int64_t rejected() const { return rejected_; }
  int64_t resets() const { return resets_; }

 private:
  Eigen::Matrix3d markerCovariance(const Eigen::Matrix3d& covariance) const;
  // The candidate restart pose agrees with the previous rejected one.
  Update considerReset(const Pose2& z, const Eigen::Matrix3d& R, const Pose2& T_map_odom_implied);

  OdometryFilterOptions options_;
  std::optional<Pose2> odom_;  // the newest odometry pose
  bool valid_ = false;
  Pose2 x_;
  Eigen::Matrix3d P_ = Eigen::Matrix3d::Zero();
  std::optional<Pose2> candidate_T_map_odom_;
  int agreeing_ = 0;
  int64_t corrections_ = 0, rejected_ = 0, resets_ = 0;
};

}  // namespace cairn::markers
