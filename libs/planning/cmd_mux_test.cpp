#include "planning/cmd_mux.h"

#include <limits>

#include "core/options.h"
#include "testing/catch.h"

namespace cairn::planning {
namespace {

constexpr size_t kTeleop = 0, kNav = 1;

CmdMuxOptions teleopOverNav() {
  CmdMuxOptions options;
  options.inputs = {{"teleop", "CMD_VEL_TELEOP", 100, 0.5}, {"nav", "CMD_VEL_NAV", 10, 0.5}};
  return options;
}

Utime ms(int t) { return static_cast<Utime>(t) * 1000; }

}  // namespace

TEST_CASE("the planner drives until teleop takes over, and teleop's commands pass while it is fresh") {
  CmdMux mux(teleopOverNav());
  CHECK(mux.holderName() == "idle");
  const auto nav = mux.onCommand(kNav, {0.4, 0.1}, ms(0));
  REQUIRE(nav);
  CHECK(nav->vx_mps == 0.4);
  CHECK(mux.holderName() == "nav");
  const auto teleop = mux.onCommand(kTeleop, {-0.2, 0.0}, ms(50));
  REQUIRE(teleop);
  CHECK(teleop->vx_mps == -0.2);
  CHECK(mux.holderName() == "teleop");
  // The planner keeps publishing; none of it reaches the base.
  for (int t = 60; t < 400; t += 50) CHECK_FALSE(mux.onCommand(kNav, {0.4, 0.1}, ms(t)));
  CHECK(mux.counts(kNav).overridden == 7);
  CHECK(mux.counts(kNav).forwarded == 1);
  CHECK(mux.counts(kTeleop).forwarded == 1);
}

TEST_CASE("a teleop stop holds the robot still until teleop's timeout, then the planner has it back") {
  CmdMux mux(teleopOverNav());
  mux.onCommand(kNav, {0.4, 0.0}, ms(0));
  mux.onCommand(kTeleop, {0.3, 0.0}, ms(10));
  const auto stop = mux.onCommand(kTeleop, {0.0, 0.0}, ms(100));  // the dead-man released
  REQUIRE(stop);
  CHECK(stop->vx_mps == 0.0);
  // Within teleop's 0.5 s the planner is still overridden.
  CHECK_FALSE(mux.onCommand(kNav, {0.4, 0.0}, ms(550)));
  CHECK_FALSE(mux.update(ms(590)));
  CHECK(mux.holderName() == "teleop");
  // After it the planner's next command passes; no stop in between (the planner is fresh).
  CHECK_FALSE(mux.update(ms(610)));
  CHECK(mux.holderName() == "nav");
  const auto back = mux.onCommand(kNav, {0.4, 0.0}, ms(620));
  REQUIRE(back);
  CHECK(back->vx_mps == 0.4);
  CHECK(mux.stops() == 0);
}

TEST_CASE("a silent holder with nobody below it releases the output with one stop") {
  CmdMux mux(teleopOverNav());
  mux.onCommand(kTeleop, {0.3, 0.5}, ms(0));  // driving, then the page went away
  CHECK_FALSE(mux.update(ms(400)));
  const auto stop = mux.update(ms(501));
  REQUIRE(stop);
  CHECK(stop->vx_mps == 0.0);
  CHECK(stop->yaw_rate_radps == 0.0);
  CHECK(mux.holderName() == "idle");
  CHECK_FALSE(mux.update(ms(600)));  // once
  CHECK(mux.stops() == 1);
}

TEST_CASE("a stale planner does not hold the output against a later lower input, nor is a stale teleop revived") {
  CmdMuxOptions options = teleopOverNav();
  options.inputs.push_back({"joystick", "CMD_VEL_JOY", 50, 0.2});
  CmdMux mux(options);
  mux.onCommand(kTeleop, {0.1, 0.0}, ms(0));
  CHECK_FALSE(mux.onCommand(2, {0.2, 0.0}, ms(100)));
  CHECK(mux.onCommand(2, {0.2, 0.0}, ms(600)));  // teleop timed out at 500 ms
  CHECK(mux.holderName() == "joystick");
  CHECK(mux.onCommand(kNav, {0.4, 0.0}, ms(900)));  // the joystick timed out at 800 ms
}

TEST_CASE("commands that are not finite are counted and do not refresh their input") {
  CmdMux mux(teleopOverNav());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(mux.onCommand(kTeleop, {nan, 0.0}, ms(0)));
  CHECK(mux.counts(kTeleop).rejected == 1);
  CHECK(mux.holderName() == "idle");
  CHECK(mux.onCommand(kNav, {0.4, 0.0}, ms(10)));
}

TEST_CASE("mux options need inputs with distinct names, channels and priorities") {
  CHECK_NOTHROW(CmdMux(teleopOverNav()));
  CHECK_THROWS_AS(CmdMux(CmdMuxOptions{}), options::Error);
  CmdMuxOptions same_priority = teleopOverNav();
  same_priority.inputs[1].priority = 100;
  CHECK_THROWS_WITH(CmdMux(same_priority), Catch::Contains("priority 100 appears twice"));
  CmdMuxOptions same_channel = teleopOverNav();
  same_channel.inputs[1].channel = "CMD_VEL_TELEOP";
  CHECK_THROWS_WITH(CmdMux(same_channel), Catch::Contains("channel 'CMD_VEL_TELEOP' appears twice"));
  CmdMuxOptions bad_timeout = teleopOverNav();
  bad_timeout.inputs[0].timeout_s = 0.0;
  CHECK_THROWS_WITH(CmdMux(bad_timeout), Catch::Contains("inputs[0].timeout_s"));
}

}  // namespace cairn::planning
