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

// The wheels read 4 % short in the first half only: a wheel fit on the first half carries
// that scale into the second, where it makes the error worse.
TEST_CASE("an effect that fits the first half but makes the held-out error worse is dropped, and says why") {
  testing::TrueModel truth;
  truth.early_common_scale = 1.04;
  const CalibrationResult r = run(truth);
  std::string names;
  for (const auto& e : r.effects) names += e.name + " ";
  INFO("effects: " << names);
  CHECK(r.after.translation_rmse_m <= 1.02 * r.before.translation_rmse_m);
  CHECK(r.after.heading_rmse_deg <= 1.02 * r.before.heading_rmse_deg);
  CHECK(find(r, "wheel_radii") == nullptr);
  bool dropped = false;
  for (const auto& round : r.rounds) {
    for (const auto& s : round.scores) {
      if (s.name == "wheel_radii" && s.delta_bic < -10.0) {
        CHECK_FALSE(s.accepted);
        CHECK(s.verdict.rfind("rejected: held-out", 0) == 0);
        dropped = true;
      }
    }
  }
  CHECK(dropped);
}

TEST_CASE("a candidate is accepted only when both BIC and the held-out squares say so") {
  SelectionOptions options;
  CandidateScore s;
  s.name = "wheel_radii";
  s.delta_bic = -50.0;
  s.heldout_improvement = 0.3;
  judgeCandidate(&s, options);
  CHECK(s.accepted);
  CHECK(s.verdict == "significant");
  s.heldout_improvement = 0.01;
  judgeCandidate(&s, options);
  CHECK_FALSE(s.accepted);
  CHECK(s.verdict.rfind("rejected: held-out residual squares", 0) == 0);
  s.delta_bic = -5.0;
  s.heldout_improvement = 0.3;
  judgeCandidate(&s, options);
  CHECK_FALSE(s.accepted);
  CHECK(s.verdict.rfind("rejected: BIC", 0) == 0);
}

// A wheel scale fitted where the wheels read 3 % short, on a drive where they do not:
// with it the held-out translation is worse than without, so it goes.
TEST_CASE("an effect of the model that makes a held-out error figure worse is the one to drop") {
  const PreparedData data = prepare(testing::syntheticDrive({}), 0.0);
  const Predictor predictor(data.wheels, positionsAt(data.reference, data.wheels), 0.33, &data.gyro);
  const auto windows = makeWindows(data.reference, data.wheels, &data.gyro, WindowOptions{}, WindowKind::kDuration);
  const auto eval = makeWindows(data.reference, data.wheels, &data.gyro, WindowOptions{}, WindowKind::kPathLength);
  ModelState model;
  model.add(makeEffect("wheel_radii", testing::declaredModel()));
  model.parameters.back() = {1.03, 1.03};
  const auto drop = effectToDrop(model, predictor, windows, eval, SelectionOptions{});
  REQUIRE(drop);
  CHECK(drop->name == "wheel_radii");
  CHECK(drop->translation_change > 0.5);
  CHECK(drop->translation_z > 2.0);
  CHECK(drop->verdict.rfind("dropped: with it the held-out translation RMSE is +", 0) == 0);
  model.parameters.back() = {1.0, 1.0};  // the declared values: nothing to gain by dropping it
  CHECK_FALSE(effectToDrop(model, predictor, windows, eval, SelectionOptions{}));
}

}  // namespace
}  // namespace cairn::calib
