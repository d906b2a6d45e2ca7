#include "calib/calibrator.h"

#include "calib/synthetic_drive_test.h"
#include "testing/catch.h"

namespace cairn::calib {
namespace {

const EffectEstimate* find(const CalibrationResult& r, const std::string& name) {
  for (const auto& e : r.effects) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

double reported(const EffectEstimate& e, const std::string& name) {
  for (const auto& v : e.reported) {
    if (v.name == name) return v.value;
  }
  FAIL("no reported value " << name);
  return 0.0;
}

CalibrationResult run(const testing::TrueModel& truth) {
  const PreparedData data = prepare(testing::syntheticDrive(truth), 0.0);
  return calibrate(data, testing::declaredModel(), CalibrationOptions{});
}

TEST_CASE("with the declared model true and noisy SLAM, nothing significant is found") {
  const CalibrationResult r = run({});
  CHECK(r.effects.empty());
  REQUIRE_FALSE(r.rounds.empty());
  CHECK(r.rounds.back().chosen.empty());
  CHECK(r.after.translation_rmse_m == Approx(r.before.translation_rmse_m));
}

TEST_CASE("unequal wheel radii and a wider track are named and recovered jointly") {
  testing::TrueModel truth;
  truth.scale_right = 1.008;
  truth.scale_left = 0.997;
  truth.track_scale = 1.04;
  const CalibrationResult r = run(truth);
  const EffectEstimate* radii = find(r, "wheel_radii");
  const EffectEstimate* track = find(r, "track_width");
  REQUIRE(radii);
  REQUIRE(track);
  std::string names;
  for (const auto& e : r.effects) names += e.name + "=" + std::to_string(e.parameters[0]) + " ";
  INFO(names);
  CHECK(r.effects.size() == 2);
  CHECK(reported(*radii, "radius_ratio_right_left") == Approx(1.008 / 0.997).epsilon(0.001));
  CHECK(reported(*track, "track_width_scale") == Approx(1.04).epsilon(0.01));
  CHECK(r.after.translation_rmse_m < 0.5 * r.before.translation_rmse_m);
}

TEST_CASE("a lidar mount offset is found from the SLAM increments") {
  testing::TrueModel truth;
  truth.mount_offset = Pose2(-0.04, 0.03, degToRad(1.5));
  const CalibrationResult r = run(truth);
  const EffectEstimate* mount = find(r, "lidar_mount");
  REQUIRE(mount);
  CHECK(reported(*mount, "offset_x_m") == Approx(-0.04).margin(0.01));
  CHECK(reported(*mount, "offset_y_m") == Approx(0.03).margin(0.01));
  CHECK(reported(*mount, "offset_yaw_deg") == Approx(1.5).margin(0.2));
}

TEST_CASE("a lidar time offset is found and starts from the yaw-rate cross-correlation") {
  testing::TrueModel truth;
  truth.time_offset_s = 0.04;
  const CalibrationResult r = run(truth);
  CHECK(r.lag.valid);
  CHECK(r.lag.lag_s == Approx(0.04).margin(0.01));
  const EffectEstimate* offset = find(r, "lidar_time_offset");
  REQUIRE(offset);
  CHECK(reported(*offset, "lidar_time_offset_s") == Approx(0.04).margin(0.005));
}

TEST_CASE("gyro bias and scale are found against the SLAM heading") {
  testing::TrueModel truth;
  truth.gyro_bias = 0.01;
  truth.gyro_scale = 1.02;
  const CalibrationResult r = run(truth);
  const EffectEstimate* gyro = find(r, "gyro_bias_scale");
  REQUIRE(gyro);
  CHECK(reported(*gyro, "gyro_bias_radps") == Approx(0.01).margin(0.001));
  CHECK(reported(*gyro, "gyro_scale") == Approx(1.02).margin(0.005));
  CHECK(r.after.gyro_heading_rmse_deg < 0.5 * r.before.gyro_heading_rmse_deg);
  REQUIRE(std::isfinite(gyro->reported_stddev[0]));
  CHECK(gyro->reported_stddev[0] < 0.001);
}

}  // namespace
}  // namespace cairn::calib
