#include "calib/effect.h"

#include "calib/model.h"
#include "calib/sensor_effects.h"
#include "calib/wheel_effects.h"
#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::calib {
namespace {

DeclaredModel declared() {
  DeclaredModel d;
  d.T_base_laser = Pose2(0.1, 0.02, 0.05);
  return d;
}

TEST_CASE("every built-in effect is made by name, sized like its names and priors, and neutral at identity") {
  for (const std::string& name : builtinEffectNames()) {
    const auto effect = makeEffect(name, declared());
    CHECK(effect->name() == name);
    CHECK(effect->parameterNames().size() == effect->size());
    CHECK(effect->priorStddev().size() == effect->size());
    const auto p = effect->identity();
    double left = 1.0, right = 2.0, scale = 1.0, bias = 0.0;
    effect->wheels(p.data(), {0, 0}, &left, &right);
    effect->gyro(p.data(), &scale, &bias);
    CHECK(left == 1.0);
    CHECK(right == 2.0);
    CHECK(scale == 1.0);
    CHECK(bias == 0.0);
    CHECK(effect->trackWidth(p.data(), 0.3) == 0.3);
    CHECK(effect->odometryTime(p.data(), 3.0) == 3.0);
    CHECK(effect->slamIncrement(p.data(), Pose2(1, 2, 0.3)).isApprox(Pose2(1, 2, 0.3)));
    CHECK_FALSE(effect->patch(p.data()).empty());
  }
  CHECK_THROWS_AS(makeEffect("flux_capacitor", declared()), std::invalid_argument);
}

TEST_CASE("the lidar mount effect predicts what SLAM with the declared mount sees") {
  const LidarMountEffect effect(declared());
  const std::vector<double> p{-0.04, 0.03, degToRad(2.0)};
  const Pose2 T_true = effect.trueMount(p.data());
  const Pose2 B0(1.0, 2.0, 0.3), B1(1.8, 2.4, 0.9);  // the true base at two times
  // SLAM matches the true laser pose and reports it through the declared mount.
  const Pose2 S0 = B0 * T_true * declared().T_base_laser.inverse();
  const Pose2 S1 = B1 * T_true * declared().T_base_laser.inverse();
  CHECK(effect.slamIncrement(p.data(), B0.between(B1)).isApprox(S0.between(S1), 1e-12));
}

TEST_CASE("region slip acts only inside its box, and the report and patch carry corrected values") {
  const RegionSlipEffect slip(declared(), Eigen::Vector4d(0, 0, 10, 2));
  const double p = 0.25;
  double left = 1.0, right = 1.0;
  slip.wheels(&p, {5, 1}, &left, &right);
  CHECK(left == Approx(0.75));
  left = 1.0;
  slip.wheels(&p, {5, 3}, &left, &right);
  CHECK(left == 1.0);

  const WheelRadiiEffect radii(declared());
  const std::vector<double> scales{1.0, 1.01};
  const auto patch = radii.patch(scales.data());
  REQUIRE(patch.size() == 2);
  CHECK(patch[1].file == "drivers/base.yaml");
  CHECK(patch[1].key == "odometry.wheel_radius_right_m");
  CHECK(patch[1].value[0] == Approx(0.077 * 1.01));
  for (const auto& entry : slip.patch(&p)) CHECK(entry.file == kCalibratorOnly);  // no process applies a slip map
}

TEST_CASE("dead reckoning through the model's effects matches the declared integration at identity") {
  std::vector<WheelSample> wheels{{0, 0.0, 0.0}, {1, 0.1, 0.12}, {2, 0.2, 0.25}};
  ModelState model;
  const auto plain = deadReckoning(model, wheels, {}, 0.33);
  model.add(makeEffect("track_width", declared()));
  model.parameters[0][0] = 2.0;
  const auto wide = deadReckoning(model, wheels, {}, 0.33);
  REQUIRE(plain.size() == 3);
  CHECK(wide.back().pose.yaw() == Approx(0.5 * plain.back().pose.yaw()));
}

}  // namespace
}  // namespace cairn::calib
