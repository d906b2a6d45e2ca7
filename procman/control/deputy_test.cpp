#include "control/deputy.h"

#include "control/test_clock.h"
#include "testing/catch.h"

namespace cairn::procman {
namespace {

CommandOrder order(const std::string& name, const std::string& host, bool run, int generation = 0) {
  CommandOrder o;
  o.spec.name = name;
  o.spec.argv = {"sleep", "30"};
  o.host = host;
  o.run = run;
  o.restart_generation = generation;
  return o;
}

const DeputyCommandStatus* find(const std::vector<DeputyCommandStatus>& all, const std::string& name) {
  for (const auto& s : all) {
    if (s.status.name == name) return &s;
  }
  return nullptr;
}

bool until(Deputy& d, const std::function<bool()>& done) {
  return testing::tickUntil([&](double now) { d.tick(now); }, done, 10.0);
}

bool running(const Deputy& d, const std::string& name) {
  const auto all = d.statuses();
  const auto* s = find(all, name);
  return s && s->status.state == CommandState::kRunning;
}

}  // namespace

TEST_CASE("a deputy runs the commands of its host only, as the orders say") {
  Deputy robot("robot", "");
  robot.applyOrders({order("lidar", "robot", true), order("dashboard", "laptop", true), order("mapper", "robot", false)});
  REQUIRE(until(robot, [&] { return running(robot, "lidar"); }));
  const auto all = robot.statuses();
  CHECK(all.size() == 2);
  CHECK(find(all, "dashboard") == nullptr);
  CHECK(find(all, "mapper")->status.state == CommandState::kStopped);
}

TEST_CASE("orders are the full state: a command left out is stopped and forgotten") {
  Deputy robot("robot", "");
  robot.applyOrders({order("lidar", "robot", true), order("base", "robot", true)});
  REQUIRE(until(robot, [&] { return running(robot, "lidar") && running(robot, "base"); }));
  robot.applyOrders({order("base", "robot", true)});
  REQUIRE(until(robot, [&] { return robot.statuses().size() == 1; }));
  CHECK(running(robot, "base"));
}

TEST_CASE("a new restart generation restarts exactly once") {
  Deputy robot("robot", "");
  robot.applyOrders({order("lidar", "robot", true, 0)});
  REQUIRE(until(robot, [&] { return running(robot, "lidar"); }));
  const int first = find(robot.statuses(), "lidar")->status.pid;
  for (int i = 0; i < 3; ++i) robot.applyOrders({order("lidar", "robot", true, 1)});  // repeated orders
  REQUIRE(until(robot, [&] { return running(robot, "lidar") && find(robot.statuses(), "lidar")->status.pid != first; }));
  const int second = find(robot.statuses(), "lidar")->status.pid;
  robot.applyOrders({order("lidar", "robot", true, 1)});
  const double t0 = testing::now();
  until(robot, [&] { return testing::now() - t0 > 0.3; });
  CHECK(find(robot.statuses(), "lidar")->status.pid == second);
  CHECK(find(robot.statuses(), "lidar")->restart_generation == 1);
}

TEST_CASE("stopAll leaves no child behind") {
  Deputy all("*", "");
  all.applyOrders({order("a", "robot", true), order("b", "laptop", true)});
  REQUIRE(until(all, [&] { return running(all, "a") && running(all, "b"); }));
  CHECK(all.stopAll(5.0));
  CHECK_FALSE(all.anyAlive());
}

}  // namespace cairn::procman
