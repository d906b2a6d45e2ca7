#include "sim/robot_model.h"

#include "testing/catch.h"

namespace cairn::sim {

TEST_CASE("the PWM map is linear with a dead band and inverts") {
  TrackedOptions t;
  CHECK(pwmToSpeed(t, 100) == 0.0);  // 0.0032 * 100 - 0.4045 < 0
  CHECK(pwmToSpeed(t, 200) == Approx(0.0032 * 200 - 0.4045));
  CHECK(pwmToSpeed(t, -200) == Approx(-(0.0032 * 200 - 0.4045)));
  CHECK(pwmToSpeed(t, speedToPwm(t, 0.3)) == Approx(0.3));
  CHECK(speedToPwm(t, 10.0) == t.max_pwm);
}

TEST_CASE("a nominal differential base does what it is told, within its limits") {
  RobotOptions robot;
  RobotModel model(robot, EffectsOptions{});
  BaseMotion m;
  for (int i = 0; i < 2000; ++i) m = model.step(0.5, 0.3, 0.001, 0, 0);
  CHECK(m.vx_mps == Approx(0.5));
  CHECK(m.yaw_rate_radps == Approx(0.3));
  // Acceleration limit: 1 m/s^2 means 0.1 m/s after 0.1 s.
  RobotModel fresh(robot, EffectsOptions{});
  for (int i = 0; i < 100; ++i) m = fresh.step(5.0, 0.0, 0.001, 0, 0);
  CHECK(m.vx_mps == Approx(0.1));
  for (int i = 0; i < 5000; ++i) m = fresh.step(5.0, 0.0, 0.001, 0, 0);
  CHECK(m.vx_mps == Approx(robot.max_speed_mps));
}

TEST_CASE("wheel radius, track width and slip effects change the true motion") {
  RobotOptions robot;
  EffectsOptions effects;
  effects.wheel_radius_scale_right = 1.02;
  effects.track_width_scale = 1.1;
  SlipRegion ice;
  ice.box_xyxy_m = {10, 10, 20, 20};
  ice.slip_ratio = 0.3;
  effects.slip_regions = {ice};
  RobotModel model(robot, effects);
  BaseMotion m;
  for (int i = 0; i < 2000; ++i) m = model.step(0.5, 0.0, 0.001, 0, 0);
  // The right wheel is 2% larger: the robot drives faster and turns left.
  CHECK(m.vx_mps == Approx(0.5 * 1.01));
  CHECK(m.yaw_rate_radps == Approx(0.5 * 0.02 / (robot.track_width_m * 1.1)));
  const BaseMotion on_ice = model.step(0.5, 0.0, 0.001, 15, 15);
  CHECK(on_ice.vx_mps == Approx(0.5 * 1.01 * 0.7));
  // Encoders see the commanded wheel rotation either way.
  CHECK(on_ice.left_wheel_radps == Approx(m.left_wheel_radps));
}

TEST_CASE("a tracked base slips more when it turns") {
  RobotOptions robot;
  robot.model = "tracked";
  RobotModel model(robot, EffectsOptions{});
  BaseMotion straight, turning;
  for (int i = 0; i < 3000; ++i) straight = model.step(0.4, 0.0, 0.001, 0, 0);
  CHECK(straight.vx_mps == Approx(0.4 * (1 - robot.tracked.slip_base)).epsilon(1e-3));
  // Slow enough that neither track saturates at max_pwm.
  for (int i = 0; i < 3000; ++i) turning = model.step(0.2, 0.5, 0.001, 0, 0);
  const double slip = robot.tracked.slip_base + robot.tracked.slip_per_yaw_rate * 0.5;
  CHECK(turning.yaw_rate_radps == Approx(0.5 * (1 - slip)).epsilon(1e-3));
  CHECK(turning.left_pwm < turning.right_pwm);
}

}  // namespace cairn::sim
