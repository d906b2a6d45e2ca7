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
  bool rejected = false;
  for (const auto& round : r.rounds) {
    for (const auto& s : round.scores) {
      if (s.name == "wheel_radii" && s.delta_bic < -10.0) {
        CHECK_FALSE(s.accepted);
        CHECK(s.verdict.rfind("rejected: held-out", 0) == 0);
        CHECK(s.heldout_z < 0.0);  // worse on the held-out windows
        rejected = true;
      }
    }
  }
  CHECK(rejected);
}

TEST_CASE("a candidate is accepted only when both BIC and the paired held-out windows say so") {
  SelectionOptions options;
  CandidateScore s;
  s.name = "wheel_radii";
  s.delta_bic = -50.0;
  s.heldout_improvement = 0.3;
  s.heldout_z = 5.0;
  judgeCandidate(&s, options);
  CHECK(s.accepted);
  CHECK(s.verdict == "significant");
  s.heldout_z = 1.0;  // better on the held-out windows, but within their noise
  judgeCandidate(&s, options);
  CHECK_FALSE(s.accepted);
  CHECK(s.verdict.rfind("rejected: held-out windows", 0) == 0);
  s.heldout_z = 5.0;
  s.delta_bic = -5.0;
  judgeCandidate(&s, options);
  CHECK_FALSE(s.accepted);
  CHECK(s.verdict.rfind("rejected: BIC", 0) == 0);
  // Scan-only effects are judged by how many standard errors the fitting part's scans improve.
  s.delta_bic = std::numeric_limits<double>::quiet_NaN();
  s.fit_z = 3.0;
  judgeCandidate(&s, options);
  CHECK(s.verdict.rfind("rejected: the fitting part's scans", 0) == 0);
  s.fit_z = 9.0;
  judgeCandidate(&s, options);
  CHECK(s.accepted);
}

// A wheel scale fitted where the wheels read 3 % short, on a drive where they do not:
// against the model without it, it fails the rule a new candidate must pass, so it goes;
// at the declared values it explains nothing and goes too.
TEST_CASE("an effect of the model that no longer earns its place is the one to drop") {
  const PreparedData data = prepare(testing::syntheticDrive({}), 0.0);
  const Predictor predictor(data.wheels, positionsAt(data.reference, data.wheels), 0.33, &data.gyro);
  const auto windows = makeWindows(data.reference, data.wheels, &data.gyro, WindowOptions{}, WindowKind::kDuration);
  std::vector<Window> train, test;
  for (const Window& w : windows) (w.t1_s < 60.0 ? train : test).push_back(w);
  ModelState model;
  model.add(makeEffect("wheel_radii", testing::declaredModel()));
  model.parameters.back() = {1.03, 1.03};
  const auto drop = effectToDrop(model, predictor, train, test, SelectionOptions{});
  REQUIRE(drop);
  CHECK(drop->name == "wheel_radii");
  CHECK(drop->score.delta_bic > 0.0);
  CHECK(drop->score.heldout_z < -2.0);
  CHECK(drop->verdict.rfind("dropped: against the rest of the model refitted without it, ", 0) == 0);
  model.parameters.back() = {1.0, 1.0};
  REQUIRE(effectToDrop(model, predictor, train, test, SelectionOptions{}));
}

// The issue-23 case: radii off by +1.2 % and -0.4 % and the track 8 % wider. Alone each
// explains part of the turns; together they explain the drive, and neither is dropped.
TEST_CASE("coupled wheel radii and track width are found together and kept") {
  testing::TrueModel truth;
  truth.scale_left = 1.012;
  truth.scale_right = 0.996;
  truth.track_scale = 1.08;
  const CalibrationResult r = run(truth);
  REQUIRE(find(r, "wheel_radii"));
  REQUIRE(find(r, "track_width"));
  CHECK(r.dropped.empty());
  CHECK(reported(*find(r, "track_width"), "track_width_scale") == Approx(1.08).epsilon(0.005));
  CHECK(r.after.heading_rmse_deg < 0.3 * r.before.heading_rmse_deg);
}

}  // namespace
}  // namespace cairn::calib
