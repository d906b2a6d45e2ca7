#include "fusion_messages.h"

#include <cmath>

#include <Eigen/Geometry>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::fusion {
namespace {

cairn::imu_t restingImu() {
  cairn::imu_t msg{};
  msg.utime = 100;
  msg.has_orientation = false;
  msg.orientation_wxyz[0] = 1.0;
  msg.angular_velocity_radps[2] = 0.2;
  msg.angular_velocity_covariance[8] = 1e-4;
  msg.linear_acceleration_mps2[2] = 9.80665;
  msg.orientation_covariance[0] = -1.0;
  return msg;
}

cairn::gps_fix_t fix(double lat, double lon) {
  cairn::gps_fix_t msg{};
  msg.utime = 5;
  msg.latitude_deg = lat;
  msg.longitude_deg = lon;
  msg.position_covariance_m2[0] = msg.position_covariance_m2[4] = 4.0;
  return msg;
}

}  // namespace

TEST_CASE("wheel odometry becomes pose and twist observations with their covariance blocks") {
  cairn::wheel_odometry_t msg{};
  msg.utime = 42;
  msg.vx_mps = 0.5;
  msg.yaw_rate_radps = -0.1;
  msg.twist_covariance[0] = 0.01;
  msg.twist_covariance[8] = 0.02;
  msg.pose_covariance[4] = 0.3;
  const Observation o = fromMsg(msg);
  CHECK(o.utime == 42);
  CHECK(o.present.count() == 6);
  CHECK(o.z(kObsVx) == 0.5);
  CHECK(o.z(kObsYawRate) == -0.1);
  CHECK(o.covariance(kObsVx, kObsVx) == 0.01);
  CHECK(o.covariance(kObsYawRate, kObsYawRate) == 0.02);
  CHECK(o.covariance(kObsY, kObsY) == 0.3);
}

TEST_CASE("an IMU without orientation gives yaw rate and accelerations, no yaw") {
  const Observation o = fromMsg(restingImu(), ImuConversion{});
  CHECK_FALSE(o.present.test(kObsYaw));
  CHECK(o.present.test(kObsYawRate));
  CHECK(o.z(kObsYawRate) == 0.2);
  CHECK(o.covariance(kObsYawRate, kObsYawRate) == 1e-4);
  CHECK(o.z(kObsAx) == 0.0);
}

TEST_CASE("the gyro bias and scale from cairn-calibrate correct the yaw rate and its variance") {
  ImuConversion options;
  options.gyro_bias_radps = 0.01;
  options.gyro_scale = 1.05;
  const Observation o = fromMsg(restingImu(), options);
  CHECK(o.z(kObsYawRate) == Approx((0.2 - 0.01) / 1.05));
  CHECK(o.covariance(kObsYawRate, kObsYawRate) == Approx(1e-4 / (1.05 * 1.05)));
  CHECK_THROWS_AS(options::loadString<ImuConversion>("gyro_scale: 0.0"), options::Error);
}

TEST_CASE("an IMU with orientation gives yaw, and gravity leaves the accelerations of a tilted IMU") {
  cairn::imu_t msg = restingImu();
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitX());
  msg.has_orientation = true;
  msg.orientation_wxyz[0] = q.w();
  msg.orientation_wxyz[1] = q.x();
  msg.orientation_wxyz[2] = q.y();
  msg.orientation_wxyz[3] = q.z();
  const Eigen::Vector3d specific_force = q.conjugate() * Eigen::Vector3d(0, 0, 9.80665);
  for (int i = 0; i < 3; ++i) msg.linear_acceleration_mps2[i] = specific_force(i);
  const Observation o = fromMsg(msg, ImuConversion{});
  CHECK(o.present.test(kObsYaw));
  CHECK(o.z(kObsYaw) == Approx(0.7));
  CHECK(o.z(kObsAx) == Approx(0.0).margin(1e-9));
  CHECK(o.z(kObsAy) == Approx(0.0).margin(1e-9));
  ImuConversion keep_gravity;
  keep_gravity.remove_gravity = false;
  CHECK(std::abs(fromMsg(msg, keep_gravity).z(kObsAx)) > 0.5);
}

TEST_CASE("an IMU orientation that is not a rotation gives a yaw the fuser rejects") {
  cairn::imu_t msg = restingImu();
  msg.has_orientation = true;
  msg.orientation_wxyz[0] = 0.0;
  CHECK(std::isnan(fromMsg(msg, ImuConversion{}).z(kObsYaw)));
}

TEST_CASE("a rotated IMU mount gives the base's yaw, yaw rate and accelerations") {
  // The Husky of robot_localization's test1.bag: imu_link is base_link turned by
  // roll +90 deg, then yaw -90 deg; its y axis points up.
  ImuConversion mount;
  mount.mount_rpy_rad = {M_PI / 2, 0.0, -M_PI / 2};
  const Eigen::Matrix3d R_base_imu = mountRotation(mount);
  CHECK((R_base_imu * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
  // The base heads 0.6 rad, turns at 0.3 rad/s and speeds up at 1 m/s^2.
  const Eigen::Quaterniond q_world_base(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond q_world_imu = q_world_base * Eigen::Quaterniond(R_base_imu);
  const Eigen::Vector3d rate_imu = R_base_imu.transpose() * Eigen::Vector3d(0.0, 0.0, 0.3);
  const Eigen::Vector3d specific_force_imu =
      R_base_imu.transpose() * (Eigen::Vector3d(1.0, 0.0, 0.0) + q_world_base.conjugate() * Eigen::Vector3d(0, 0, 9.80665));
  cairn::imu_t msg = restingImu();
  msg.has_orientation = true;
  msg.orientation_wxyz[0] = q_world_imu.w();
  msg.orientation_wxyz[1] = q_world_imu.x();
  msg.orientation_wxyz[2] = q_world_imu.y();
  msg.orientation_wxyz[3] = q_world_imu.z();
  for (int i = 0; i < 3; ++i) {
    msg.angular_velocity_radps[i] = rate_imu(i);
    msg.linear_acceleration_mps2[i] = specific_force_imu(i);
  }
  msg.angular_velocity_covariance[0] = 1e-6;  // the IMU's x axis is the base's -y
  msg.angular_velocity_covariance[4] = 4e-4;  // its y axis, the base's z
  msg.angular_velocity_covariance[8] = 1e-6;
  const Observation o = fromMsg(msg, mount);
  CHECK(o.z(kObsYaw) == Approx(0.6));
  CHECK(o.z(kObsYawRate) == Approx(0.3));
  CHECK(o.covariance(kObsYawRate, kObsYawRate) == Approx(4e-4));
  CHECK(o.z(kObsAx) == Approx(1.0));
  CHECK(o.z(kObsAy) == Approx(0.0).margin(1e-9));
  // Without the mount the same message says something else: the yaw rate is about a
  // horizontal axis of the base.
  const Observation unmounted = fromMsg(msg, ImuConversion{});
  CHECK(std::abs(unmounted.z(kObsYawRate)) < 1e-9);
  CHECK(std::abs(angleDiff(unmounted.z(kObsYaw), 0.6)) > 0.5);
}

TEST_CASE("a mount with an angle that is not finite is refused by the options") {
  ImuConversion mount;
  std::string error;
  CHECK(mount.isValid(&error));
  mount.mount_rpy_rad = {0.0, NAN, 0.0};
  CHECK_FALSE(mount.isValid(&error));
  CHECK(error.find("mount_rpy_rad") != std::string::npos);
}

TEST_CASE("GPS fixes project into the odom frame from the first fix, and bad fixes are refused") {
  GpsConversion one_fix;
  one_fix.datum_average_fixes = 1;
  GpsProjector projector(one_fix);
  std::string reason = "x";
  CHECK_FALSE(projector.project(fix(48.8566, 2.3522), &reason));  // places the datum
  CHECK(reason.empty());
  CHECK(projector.aligned());
  const auto same = projector.project(fix(48.8566, 2.3522), &reason);
  REQUIRE(same);
  CHECK(same->z.head<2>().norm() < 1e-6);
  CHECK(same->covariance(kObsX, kObsX) == 4.0);
  const auto north = projector.project(fix(48.8576, 2.3522), &reason);
  CHECK(north->z(kObsY) == Approx(111.2).epsilon(0.002));
  auto no_fix = fix(48.0, 2.0);
  no_fix.status = -1;
  CHECK_FALSE(projector.project(no_fix, &reason));
  CHECK(reason == "no fix");
  CHECK_FALSE(projector.project(fix(NAN, 2.0), &reason));
  CHECK_FALSE(reason.empty());
  GpsConversion rotated = one_fix;
  rotated.enu_yaw_in_odom_rad = M_PI / 2;  // east is the odom frame's y axis
  GpsProjector turned(rotated);
  turned.project(fix(48.8566, 2.3522), &reason);
  const auto east = turned.project(fix(48.8566, 2.3532), &reason);
  CHECK(east->z(kObsX) == Approx(0.0).margin(1e-3));  // a parallel curves away from ENU north
  CHECK(east->z(kObsY) == Approx(73.3).epsilon(0.003));
}

TEST_CASE("the GPS datum is placed in the odom frame by the mean offset of the first fixes to the estimate") {
  GpsConversion options;
  options.datum_average_fixes = 4;
  GpsProjector projector(options);
  std::string reason;
  // The robot stands at (3, -2) in odom; its fixes scatter 1 m north and south.
  const double metre_lat = 1.0 / 111200.0;
  const double lats[] = {48.8566 + metre_lat, 48.8566 - metre_lat, 48.8566 + metre_lat, 48.8566 - metre_lat};
  for (double lat : lats) {
    CHECK_FALSE(projector.project(fix(lat, 2.3522), &reason, Eigen::Vector2d(3.0, -2.0)));
    CHECK(reason.empty());
  }
  CHECK(projector.aligned());
  // The first fix (1 m north) is the ENU origin; the mean fix is 1 m south of it.
  CHECK(projector.enuOriginInOdom().x() == Approx(3.0).margin(1e-3));
  CHECK(projector.enuOriginInOdom().y() == Approx(-1.0).margin(2e-3));
  const auto at_mean = projector.project(fix(48.8566, 2.3522), &reason);
  REQUIRE(at_mean);
  CHECK(at_mean->z(kObsX) == Approx(3.0).margin(1e-3));
  CHECK(at_mean->z(kObsY) == Approx(-2.0).margin(2e-3));
}

TEST_CASE("the estimate and status messages carry the state, covariance and statistics") {
  Estimate e;
  e.utime = 9;
  e.x << 1, 2, 0.5, 0.3, 0.0, 0.1, 0.0, 0.01;
  e.P = StateMatrix::Identity();
  e.P(kX, kYaw) = e.P(kYaw, kX) = 0.2;
  const auto pose = toPoseMsg(e, "odom", "base_link");
  CHECK(pose.x_m == 1.0);
  CHECK(pose.covariance[2] == 0.2);
  const auto full = toEstimateMsg(e, "odom", "base_link", "ukf");
  CHECK(full.gyro_bias_radps == 0.01);
  CHECK(full.covariance[kX * kStateSize + kYaw] == 0.2);
  FusionOptions options;
  options.imu.fuse[kObsYawRate] = true;
  Fuser fuser(options);
  fuser.process(Input::kImu, fromMsg(restingImu(), ImuConversion{}));
  const auto status = toStatusMsg(10, fuser, FusionChannels{});
  REQUIRE(status.num_inputs == 4);
  CHECK(status.inputs[1].input == "imu");
  CHECK(status.inputs[1].channel == "IMU");
  CHECK(status.inputs[1].fused == 1);
  CHECK(status.initialised);
}

}  // namespace cairn::fusion
