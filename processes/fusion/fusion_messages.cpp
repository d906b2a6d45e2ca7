#include "fusion_messages.h"

#include <cmath>

#include <Eigen/Geometry>

namespace cairn::fusion {
namespace {

// Places a row-major 3x3 covariance at observables (first, first + 1, first + 2).
void placeBlock(const double* cov9, int first, Observation* o) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) o->covariance(first + r, first + c) = cov9[3 * r + c];
  }
}

double yawOf(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace

Observation fromMsg(const cairn::wheel_odometry_t& msg) {
  Observation o;
  o.utime = msg.utime;
  o.z << msg.x_m, msg.y_m, msg.yaw_rad, msg.vx_mps, msg.vy_mps, msg.yaw_rate_radps, 0.0, 0.0;
  o.present.set(kObsX).set(kObsY).set(kObsYaw).set(kObsVx).set(kObsVy).set(kObsYawRate);
  placeBlock(msg.pose_covariance, kObsX, &o);
  placeBlock(msg.twist_covariance, kObsVx, &o);
  return o;
}

Eigen::Matrix3d mountRotation(const ImuConversion& options) {
  const std::vector<double>& rpy = options.mount_rpy_rad;
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Observation fromMsg(const cairn::imu_t& msg, const ImuConversion& options) {
  Observation o;
  o.utime = msg.utime;
  const Eigen::Matrix3d R_base_imu = mountRotation(options);
  using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  Eigen::Vector3d accel(msg.linear_acceleration_mps2);
  if (msg.has_orientation) {
    const Eigen::Quaterniond q_world_imu(msg.orientation_wxyz[0], msg.orientation_wxyz[1], msg.orientation_wxyz[2],
                                         msg.orientation_wxyz[3]);
    const double norm = q_world_imu.norm();
    const bool rotation = norm > 0.5 && std::isfinite(norm);
    if (rotation) {
      const Eigen::Quaterniond q_world_base = q_world_imu.normalized() * Eigen::Quaterniond(R_base_imu.transpose());
      o.z(kObsYaw) = yawOf(q_world_base);
    } else {
      o.z(kObsYaw) = NAN;  // not a rotation: rejected
    }
    // The orientation error is taken about the world axes, so the mount leaves it alone.
    o.covariance(kObsYaw, kObsYaw) = msg.orientation_covariance[8];
    o.present.set(kObsYaw);
    if (options.remove_gravity && rotation) {
      accel -= q_world_imu.normalized().conjugate() * Eigen::Vector3d(0.0, 0.0, options.gravity_mps2);
    }
  }
  const Eigen::Vector3d rate_base = R_base_imu * Eigen::Vector3d(msg.angular_velocity_radps);
  const Eigen::Vector3d accel_base = R_base_imu * accel;
  const Eigen::Matrix3d rate_cov =
      R_base_imu * Eigen::Map<const RowMajor3>(msg.angular_velocity_covariance) * R_base_imu.transpose();
  const Eigen::Matrix3d accel_cov =
      R_base_imu * Eigen::Map<const RowMajor3>(msg.linear_acceleration_covariance) * R_base_imu.transpose();
  o.z(kObsYawRate) = (rate_base.z() - options.gyro_bias_radps) / options.gyro_scale;
  o.covariance(kObsYawRate, kObsYawRate) = rate_cov(2, 2) / (options.gyro_scale * options.gyro_scale);
  o.z(kObsAx) = accel_base.x();
  o.z(kObsAy) = accel_base.y();
  o.covariance.block<2, 2>(kObsAx, kObsAx) = accel_cov.topLeftCorner<2, 2>();
  o.present.set(kObsYawRate).set(kObsAx).set(kObsAy);
  return o;
}

Observation fromMsg(const cairn::pose2_stamped_t& msg) {
  Observation o;
  o.utime = msg.utime;
  o.z.head<3>() << msg.x_m, msg.y_m, msg.yaw_rad;
  o.present.set(kObsX).set(kObsY).set(kObsYaw);
  placeBlock(msg.covariance, kObsX, &o);
  return o;
}

GpsProjector::GpsProjector(GpsConversion options) : options_(options) {
  if (!options_.datum_from_first_fix) {
    frame_.emplace(Geodetic{options_.datum_latitude_deg, options_.datum_longitude_deg, options_.datum_altitude_m});
    aligned_ = true;
  }
}

std::optional<Observation> GpsProjector::project(const cairn::gps_fix_t& msg, std::string* reason,
                                                 const std::optional<Eigen::Vector2d>& estimate_xy) {
  const Geodetic fix{msg.latitude_deg, msg.longitude_deg, msg.altitude_m};
  if (msg.status < 0) {
    *reason = "no fix";
    return std::nullopt;
  }
  if (!std::isfinite(fix.latitude_deg) || !std::isfinite(fix.longitude_deg) || !std::isfinite(fix.altitude_m) ||
      std::abs(fix.latitude_deg) > 90.0 || std::abs(fix.longitude_deg) > 180.0) {
    *reason = "coordinates not finite or out of range";
    return std::nullopt;
  }
  if (!frame_) frame_.emplace(fix);
  const Eigen::Rotation2Dd R_odom_enu(options_.enu_yaw_in_odom_rad);
  const Eigen::Vector2d p_rotated = R_odom_enu * frame_->toEnu(fix).head<2>();
  if (!aligned_) {
    offset_sum_ += estimate_xy.value_or(Eigen::Vector2d::Zero()) - p_rotated;
    origin_odom_ = offset_sum_ / ++samples_;
    aligned_ = samples_ >= options_.datum_average_fixes;
    reason->clear();
    return std::nullopt;
  }
  const Eigen::Vector2d p_odom = origin_odom_ + p_rotated;
  Eigen::Matrix2d cov_enu;
  cov_enu << msg.position_covariance_m2[0], msg.position_covariance_m2[1], msg.position_covariance_m2[3],
      msg.position_covariance_m2[4];
  Observation o;
  o.utime = msg.utime;
  o.z.head<2>() = p_odom;
  o.covariance.topLeftCorner<2, 2>() = R_odom_enu.toRotationMatrix() * cov_enu * R_odom_enu.toRotationMatrix().transpose();
  o.present.set(kObsX).set(kObsY);
  return o;
}

cairn::pose2_stamped_t toPoseMsg(const Estimate& estimate, const std::string& frame_id,
                                 const std::string& child_frame_id) {
  cairn::pose2_stamped_t msg;
  msg.utime = estimate.utime;
  msg.frame_id = frame_id;
  msg.child_frame_id = child_frame_id;
  msg.x_m = estimate.x(kX);
  msg.y_m = estimate.x(kY);
  msg.yaw_rad = estimate.x(kYaw);
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(msg.covariance) = estimate.P.topLeftCorner<3, 3>();
  return msg;
}

cairn::odometry_estimate_t toEstimateMsg(const Estimate& estimate, const std::string& frame_id,
                                         const std::string& child_frame_id, const std::string& filter) {
  cairn::odometry_estimate_t msg;
  msg.utime = estimate.utime;
  msg.frame_id = frame_id;
  msg.child_frame_id = child_frame_id;
  msg.filter = filter;
  msg.x_m = estimate.x(kX);
  msg.y_m = estimate.x(kY);
  msg.yaw_rad = estimate.x(kYaw);
  msg.vx_mps = estimate.x(kVx);
  msg.vy_mps = estimate.x(kVy);
  msg.yaw_rate_radps = estimate.x(kYawRate);
  msg.ax_mps2 = estimate.x(kAx);
  msg.gyro_bias_radps = estimate.x(kGyroBias);
  Eigen::Map<Eigen::Matrix<double, kStateSize, kStateSize, Eigen::RowMajor>>(msg.covariance) = estimate.P;
  return msg;
}

cairn::fusion_status_t toStatusMsg(Utime utime, const Fuser& fuser, const FusionChannels& channels) {
  cairn::fusion_status_t msg;
  msg.utime = utime;
  msg.filter = fuser.filterName();
  msg.initialised = fuser.initialised();
  msg.resets = fuser.resets();
  msg.last_reset = fuser.lastReset();
  msg.last_rejection = fuser.lastRejection();
  const std::string input_channels[kInputCount] = {channels.odom, channels.imu, channels.gps, channels.pose};
  for (int i = 0; i < kInputCount; ++i) {
    const InputStats& s = fuser.stats(static_cast<Input>(i));
    cairn::fusion_input_status_t in;
    in.input = inputName(static_cast<Input>(i));
    in.channel = input_channels[i];
    in.received = s.received;
    in.fused = s.fused;
    in.rejected_gate = s.rejected_gate;
    in.rejected_invalid = s.rejected_invalid;
    in.dropped_late = s.dropped_late;
    in.fused_late = s.fused_late;
    in.numerical_failures = s.numerical_failures;
    in.mean_nis = s.meanNis();
    in.mean_nis_per_dof = s.meanNisPerDof();
    msg.inputs.push_back(in);
  }
  msg.num_inputs = static_cast<int32_t>(msg.inputs.size());
  return msg;
}

}  // namespace cairn::fusion
