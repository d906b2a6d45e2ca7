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
// allows it and the options ask).
Observation fromMsg(const cairn::imu_t& msg, const ImuConversion& options);
// x, y, yaw with the message covariance (a SLAM or localizer correction).
Observation fromMsg(const cairn::pose2_stamped_t& msg);

// GPS fixes to x, y in the odom frame through a local ENU frame.
class GpsProjector {
 public:
  explicit GpsProjector(GpsConversion options);
  // nullopt with a reason for a fix with no solution or non-finite coordinates.
  std::optional<Observation> project(const cairn::gps_fix_t& msg, std::string* reason);

 private:
  GpsConversion options_;
  std::optional<EnuFrame> frame_;
};

cairn::pose2_stamped_t toPoseMsg(const Estimate& estimate, const std::string& frame_id,
                                 const std::string& child_frame_id);
cairn::odometry_estimate_t toEstimateMsg(const Estimate& estimate, const std::string& frame_id,
                                         const std::string& child_frame_id, const std::string& filter);
cairn::fusion_status_t toStatusMsg(Utime utime, const Fuser& fuser, const FusionChannels& channels);

}  // namespace cairn::fusion
