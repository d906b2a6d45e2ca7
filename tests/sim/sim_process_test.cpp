// cairn-sim as a process: offline generation is deterministic and complete; live, it
// publishes every channel over real LCM, follows CMD_VEL and counts bad commands.

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "support/process.h"
#include "testing/catch.h"
#include "testing/read_file.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cairn_sim_test_" + std::to_string(getpid()) + "_" + name)).string();
}

int generate(const std::string& config, double seconds, const std::string& out) {
  testing::ChildProcess sim({testing::binDir() + "/cairn-sim", "--config", config, "--duration", std::to_string(seconds),
                             "-o", out},
                            tempPath("children.txt"));
  return sim.waitFor(60s).value_or(-1);
}

}  // namespace

TEST_CASE("cairn-sim writes a deterministic log with every sensor channel") {
  const std::string a = tempPath("a.lcmlog"), b = tempPath("b.lcmlog");
  REQUIRE(generate("configs/sim.yaml", 20.0, a) == 0);
  REQUIRE(generate("configs/sim.yaml", 20.0, b) == 0);
  CHECK(cairn::testing::readFileBytes(a) == cairn::testing::readFileBytes(b));
  std::map<std::string, int> counts;
  bus::LogReader reader(a);
  Utime last = 0;
  while (auto event = reader.next()) {
    ++counts[event->channel];
    CHECK(event->utime >= last);
    last = event->utime;
  }
  CHECK(counts["LIDAR_SCAN"] == 199);  // the 200th sweep finishes after the end
  CHECK(counts["WHEEL_TICKS"] == 1000);
  CHECK(counts["ODOM_WHEEL"] == 1000);
  CHECK(counts["IMU"] == 3999);
  CHECK(counts["GROUND_TRUTH"] == 1000);
  CHECK(counts["STATUS_SIM"] == 21);
  CHECK(counts.count("GPS") == 0);  // indoors: off
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST_CASE("a preset with an undeclared effect changes the data, not the channels") {
  const std::string ideal = tempPath("ideal.lcmlog"), yawed = tempPath("yawed.lcmlog");
  REQUIRE(generate("configs/sim.yaml", 3.0, ideal) == 0);
  REQUIRE(generate("configs/sim/lidar_yaw.yaml", 3.0, yawed) == 0);
  std::vector<std::vector<uint8_t>> scans[2];
  int i = 0;
  for (const auto& path : {ideal, yawed}) {
    bus::LogReader reader(path);
    while (auto event = reader.next()) {
      if (event->channel == "LIDAR_SCAN") scans[i].push_back(event->data);
    }
    ++i;
  }
  REQUIRE(scans[0].size() == scans[1].size());
  CHECK(scans[0] != scans[1]);
}

TEST_CASE("cairn-sim live follows CMD_VEL and counts bad commands") {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 7) % 20000) + "?ttl=0";
  bus::LcmBus bus(url);
  std::map<std::string, int> counts;
  cairn::pose2_stamped_t truth{};
  cairn::process_status_t status{};
  bus.subscribeRaw(".*", [&](const bus::RawMessage& raw) { ++counts[raw.channel]; });
  bus.subscribe<cairn::pose2_stamped_t>("GROUND_TRUTH", [&](const auto& msg) { truth = msg; });
  bus.subscribe<cairn::process_status_t>("STATUS_SIM", [&](const auto& msg) { status = msg; });
  // Stand still (no route) so that only CMD_VEL moves the robot.
  const std::string config = tempPath("still.yaml");
  std::ofstream(config) << "extends: " << testing::sourceDir() << "/configs/sim.yaml\nroute: {waypoints_xy_m: []}\n";
  testing::ChildProcess sim({testing::binDir() + "/cairn-sim", "--config", config, "--lcm-url", url, "--speed", "4"},
                            tempPath("children.txt"));
  const auto pump = [&] { bus.handle(20); };
  REQUIRE(testing::waitUntil([&] { return counts["LIDAR_SCAN"] >= 5 && counts["IMU"] >= 50; }, pump, 15s));
  CHECK(counts["WHEEL_TICKS"] > 0);
  CHECK(counts["ODOM_WHEEL"] > 0);
  const double x0 = truth.x_m;

  cairn::twist_command_t cmd{};
  cmd.vx_mps = std::nan("");
  bus.publish("CMD_VEL", cmd);
  cmd.vx_mps = 50.0;
  bus.publish("CMD_VEL", cmd);
  cmd.vx_mps = 0.5;
  // Forward at 0.5 m/s until the robot has moved 0.5 m.
  REQUIRE(testing::waitUntil([&] { return truth.x_m > x0 + 0.5; }, [&] { bus.publish("CMD_VEL", cmd); pump(); }, 15s));
  // The NaN command stops at the bus, the impossible speed at the simulator.
  const auto counted = [&] {
    for (const auto& channel : status.channels) {
      if (channel.channel == "CMD_VEL") return channel.dropped == 1 && channel.rejected_non_finite == 1;
    }
    return false;
  };
  REQUIRE(testing::waitUntil(counted, pump, 10s));
  sim.signal(SIGINT);
  CHECK(sim.waitFor(5s).value_or(-1) == 0);
}

}  // namespace cairn
