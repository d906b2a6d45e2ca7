#include "control/sheriff.h"

#include "testing/catch.h"

namespace cairn::procman {
namespace {

Deployment twoHosts() {
  return options::loadString<Deployment>(
      "name: t\nhosts: [robot, laptop]\ncommands:\n"
      "  - {name: driver, host: robot, group: drivers, exec: 'sleep 9', env: [], working_directory: '', auto_start: true, restart: never, depends_on: [], stop_timeout_s: 1}\n"
      "  - {name: mapper, host: robot, group: mapping, exec: 'sleep 9', env: [], working_directory: '', auto_start: true, restart: never, depends_on: [driver], stop_timeout_s: 1}\n"
      "  - {name: viewer, host: laptop, group: ui, exec: 'sleep 9', env: [], working_directory: '', auto_start: false, restart: never, depends_on: [], stop_timeout_s: 1}\n");
}

bool runs(const std::vector<CommandOrder>& orders, const std::string& name) {
  for (const auto& o : orders) {
    if (o.spec.name == name) return o.run;
  }
  FAIL("no order for " << name);
  return false;
}

DeputyCommandStatus reportRunning(const std::string& name) {
  DeputyCommandStatus s;
  s.status.name = name;
  s.status.state = CommandState::kRunning;
  return s;
}

}  // namespace

TEST_CASE("a command starts only after its dependencies run") {
  Sheriff sheriff(twoHosts());
  CHECK(runs(sheriff.orders(), "driver"));
  CHECK_FALSE(runs(sheriff.orders(), "mapper"));  // waits for the driver
  CHECK_FALSE(runs(sheriff.orders(), "viewer"));  // not auto_start
  sheriff.onDeputyStatus("robot", {reportRunning("driver")}, 1.0);
  CHECK(runs(sheriff.orders(), "mapper"));
}

TEST_CASE("user actions work on names, groups and all") {
  Sheriff sheriff(twoHosts());
  CHECK(sheriff.start("ui"));
  CHECK(runs(sheriff.orders(), "viewer"));
  CHECK(sheriff.stop("all"));
  CHECK_FALSE(runs(sheriff.orders(), "driver"));
  CHECK(sheriff.restart("driver"));
  CHECK(runs(sheriff.orders(), "driver"));
  CHECK(sheriff.orders()[0].restart_generation == 1);
  CHECK_FALSE(sheriff.start("nothing"));
}

TEST_CASE("reports from the wrong host are ignored") {
  Sheriff sheriff(twoHosts());
  sheriff.onDeputyStatus("laptop", {reportRunning("driver")}, 1.0);
  CHECK(sheriff.stateOf("driver") == "unknown");
  sheriff.onDeputyStatus("robot", {reportRunning("driver")}, 1.0);
  CHECK(sheriff.allIn("drivers", "running"));
  CHECK(sheriff.table().find("driver") != std::string::npos);
}

}  // namespace cairn::procman
