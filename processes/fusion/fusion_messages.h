#pragma once

// Bus messages <-> fusion library types, unit-tested without a bus.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "cairn/fusion_status_t.hpp"
#include "cairn/gps_fix_t.hpp"
#include "cairn/imu_t.hpp"
#include "cairn/odometry_estimate_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/static_transform_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "fusion/enu.h"
#include "fusion/fuser.h"
#include "fusion_process_options.h"

namespace cairn::fusion {

// Pose (x, y, yaw) and twist (vx, vy, yaw rate) with their 3x3 covariances.
Observation fromMsg(const cairn::wheel_odometry_t& msg);
// R_base_imu from the configured mount.
Eigen::Matrix3d mountRotation(const ImuConversion& options);
// Yaw of the base when the orientation is given, yaw rate, and ax, ay, all rotated
// from the IMU into base_link by the mount (gravity removed when the orientation
// allows it and the options ask); the yaw rate corrected by the gyro bias and scale.
Observation fromMsg(const cairn::imu_t& msg, const ImuConversion& options);
// x, y, yaw with the message covariance (a SLAM or localizer correction).
Observation fromMsg(const cairn::pose2_stamped_t& msg);

// GPS fixes to x, y in the odom frame through a local ENU frame. With the datum from
// the first fix, the ENU origin's place in the odom frame is the mean offset between
// the estimate and the first datum_average_fixes fixes (without an estimate: the odom
// origin); with a configured datum it is the odom origin.
class GpsProjector {
 public:
  explicit GpsProjector(GpsConversion options);
  // nullopt with a reason for a fix with no solution or non-finite coordinates;
  // nullopt with an empty reason for a fix used to place the datum (not to be fused).
  // estimate_xy: the fused position at the fix's time, if there is one.
  std::optional<Observation> project(const cairn::gps_fix_t& msg, std::string* reason,
                                     const std::optional<Eigen::Vector2d>& estimate_xy = std::nullopt);
  bool aligned() const { return aligned_; }
  const Eigen::Vector2d& enuOriginInOdom() const { return origin_odom_; }

 private:
  GpsConversion options_;
  std::optional<EnuFrame> frame_;
  Eigen::Vector2d origin_odom_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d offset_sum_ = Eigen::Vector2d::Zero();
  int samples_ = 0;
  bool aligned_ = false;
};

cairn::pose2_stamped_t toPoseMsg(const Estimate& estimate, const std::string& frame_id,
                                 const std::string& child_frame_id);
cairn::odometry_estimate_t toEstimateMsg(const Estimate& estimate, const std::string& frame_id,
                                         const std::string& child_frame_id, const std::string& filter);
cairn::fusion_status_t toStatusMsg(Utime utime, const Fuser& fuser, const FusionChannels& channels);

}  // namespace cairn::fusion
