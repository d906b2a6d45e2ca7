#pragma once

// What the tests of a navigating deployment (sim.yaml, laptop.yaml) watch on the bus, and
// the two inputs a user gives it: a goal as a dashboard click sends it, teleop as the page's
// held key sends it.

#include <algorithm>
#include <chrono>
#include <functional>
#include <set>
#include <string>

#include "bus/lcm_bus.h"
#include "cairn/goal_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "core/time.h"
#include "support/process.h"

namespace cairn::testing {

struct NavigationWatch {
  explicit NavigationWatch(bus::LcmBus& bus_in) : bus(bus_in) {
    bus.subscribe<planner_status_t>("PLANNER_STATUS", [this](const planner_status_t& m) { status = m; });
    bus.subscribe<pose2_stamped_t>("POSE_MAP", [this](const pose2_stamped_t& m) { pose_map = m; });
    bus.subscribe<pose2_stamped_t>("GROUND_TRUTH", [this](const pose2_stamped_t& m) { truth = m; });
    bus.subscribe<process_status_t>("STATUS_.*", [this](const process_status_t& m) {
      alive.insert(m.name);
      if (m.name == "cmd-mux") mux_holder = m.state;
    });
    bus.subscribe<twist_command_t>("CMD_VEL", [this](const twist_command_t& m) {
      cmd_vel = m;
      max_cmd_vx = std::max(max_cmd_vx, m.vx_mps);
    });
  }
  NavigationWatch(const NavigationWatch&) = delete;
  NavigationWatch& operator=(const NavigationWatch&) = delete;

  void pump() { bus.handle(10); }
  bool allAlive(const std::set<std::string>& names) const {
    return std::all_of(names.begin(), names.end(), [this](const std::string& name) { return alive.count(name) > 0; });
  }
  // Every process of a navigating deployment on the simulator reports, the mapper has a pose,
  // the planner its status.
  bool started() const {
    return allAlive({"sim", "feature-extractor", "fusion", "mapper", "planner", "cmd-mux", "dashboard"}) &&
           pose_map.utime != 0 && status.utime != 0 && truth.utime != 0;
  }

  // Sends `goal` once a second until the planner takes it, or refuses it for another reason than
  // no_map (a GOAL before the planner subscribed is lost, one before its first MAP refused as a
  // click would be). True when taken.
  bool sendGoal(goal_t goal, std::chrono::milliseconds deadline) {
    const int accepted = status.goals_accepted;
    Utime sent = 0;
    waitUntil([&] { return status.goals_accepted > accepted || (status.state == "rejected" && status.plan_status != "no_map"); },
              [&] {
                if (wallUtime() - sent > 1'000'000) {
                  goal.utime = sent = wallUtime();
                  bus.publish("GOAL", goal);
                }
                pump();
              },
              deadline);
    return status.goals_accepted > accepted;
  }

  // One turn of the loop holding a teleop key: `cmd` on CMD_VEL_TELEOP at the page's 20 Hz.
  void teleop(const twist_command_t& cmd) {
    if (wallUtime() - teleop_sent > 50'000) {
      twist_command_t stamped = cmd;
      stamped.utime = teleop_sent = wallUtime();
      bus.publish("CMD_VEL_TELEOP", stamped);
    }
    pump();
  }
  // The key released: the page's one stop, now.
  void releaseTeleop() {
    teleop_sent = 0;
    teleop(twist_command_t{});
  }

  bus::LcmBus& bus;
  planner_status_t status{};
  pose2_stamped_t pose_map{}, truth{};
  std::set<std::string> alive;  // processes whose STATUS_* arrived
  std::string mux_holder;       // the state of STATUS_CMD_MUX
  twist_command_t cmd_vel{};    // what the base follows
  double max_cmd_vx = 0.0;
  Utime teleop_sent = 0;
};

}  // namespace cairn::testing
