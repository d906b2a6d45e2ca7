// Crash-safe mapping under procman (issue 22): a small live deployment (the simulator and
// a checkpointing mapper run with the flags a restartable mapper runs with) under
// cairn-procman; the mapper is killed with SIGKILL once its checkpoint holds nodes, and
// procman must restart it, and the restarted mapper must resume from the checkpoint (as
// many nodes as the checkpoint, at once) and go on mapping (more nodes after that).
// Every wait is on the state seen on the bus (procman's PM_DEPUTY_INFO, the mapper's
// SLAM_STATUS) or in the state file, with a deadline only against a hang.

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bus/lcm_bus.h"
#include "cairn/pm_deputy_info_t.hpp"
#include "cairn/slam_status_t.hpp"
#include "mapping/map_state.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

// What the test sees of the deployment on the bus.
struct Seen {
  int mapper_pid = 0;
  int mapper_restarts = 0;
  int nodes = -1;       // the last SLAM_STATUS
  long statuses = 0;    // SLAM_STATUS messages so far
};

std::string deployment(const std::string& dir, const std::string& url) {
  const std::string bin = testing::binDir();
  const std::string state = dir + "/mapper.state";
  const std::string common = "env: ['LCM_DEFAULT_URL=" + url + "'], working_directory: " + testing::sourceDir() +
                             ", auto_start: true, restart: on_failure, depends_on: [], stop_timeout_s: 5.0}\n";
  std::string text = "name: mapper_kill_test\nhosts: [local]\ncommands:\n";
  text += "  - {name: sim, host: local, group: test, exec: '" + bin + "/cairn-sim --config configs/sim.yaml', " + common;
  text += "  - {name: mapper, host: local, group: test, exec: '" + bin + "/cairn-mapper --config configs/mapper/sim.yaml" +
          " --save-state " + state + " --load-state " + state + " --checkpoint-every 1', " + common;
  const std::string path = dir + "/deployment.yaml";
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("cairn-procman restarts a mapper killed with SIGKILL and the mapper resumes from its checkpoint") {
  const std::string dir = testing::tempPath("procman_mapper_kill", "dir");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 61) % 20000) + "?ttl=0";
  const std::string state = dir + "/mapper.state";
  bus::LcmBus bus(url);
  Seen seen;
  bus.subscribe<pm_deputy_info_t>("PM_DEPUTY_INFO", [&](const pm_deputy_info_t& msg) {
    for (const auto& c : msg.commands) {
      if (c.name != "mapper") continue;
      seen.mapper_pid = c.pid;
      seen.mapper_restarts = c.restarts;
    }
  });
  bus.subscribe<slam_status_t>("SLAM_STATUS", [&](const slam_status_t& msg) {
    seen.nodes = msg.num_nodes;
    ++seen.statuses;
  });
  const auto step = [&] { bus.handle(50); };
  testing::ChildProcess procman({testing::binDir() + "/cairn-procman", "up", deployment(dir, url), "--lcm-url", url,
                                 "--no-stdin", "--log-dir", dir + "/logs"},
                                dir + "/procman.log");
  const auto why = [&] {
    std::string text;
    for (const char* name : {"procman.log", "logs/local/mapper.log", "logs/local/sim.log"}) {
      std::ifstream in(dir + "/" + name);
      text += std::string("--- ") + name + "\n" + std::string(std::istreambuf_iterator<char>(in), {});
    }
    return text;
  };

  // A checkpoint with nodes in it, and the mapper past it.
  int checkpoint_nodes = 0;
  const bool checkpointed = testing::waitUntil(
      [&] {
        std::error_code ec;
        if (seen.nodes < 5 || !std::filesystem::exists(state, ec)) return false;
        checkpoint_nodes = static_cast<int>(mapping::loadMapState(state).pose_graph.nodes.size());
        return checkpoint_nodes >= 3;
      },
      step, 120s);
  INFO(why());
  REQUIRE(checkpointed);
  const int killed_pid = seen.mapper_pid;
  REQUIRE(killed_pid > 0);
  REQUIRE(seen.mapper_restarts == 0);
  REQUIRE(::kill(killed_pid, SIGKILL) == 0);
  // The state file as the killed mapper left it: what the restarted one must start from
  // (it writes its own first checkpoint only a second after it has loaded this one).
  checkpoint_nodes = static_cast<int>(mapping::loadMapState(state).pose_graph.nodes.size());
  INFO("killed mapper pid " << killed_pid << " with a checkpoint of " << checkpoint_nodes << " nodes");

  REQUIRE(testing::waitUntil([&] { return seen.mapper_restarts >= 1 && seen.mapper_pid > 0 && seen.mapper_pid != killed_pid; },
                             step, 60s));
  // The restarted mapper's first status: the checkpoint's nodes at least.
  const long statuses_before = seen.statuses;
  REQUIRE(testing::waitUntil([&] { return seen.statuses > statuses_before; }, step, 60s));
  const int resumed_nodes = seen.nodes;
  INFO("restarted mapper pid " << seen.mapper_pid << ", first status " << resumed_nodes << " nodes");
  CHECK(resumed_nodes >= checkpoint_nodes);
  // From the file, not rebuilt from scratch (procman copies its output into the log dir).
  const auto logged = [&](const std::string& text) {
    std::ifstream in(dir + "/logs/local/mapper.log");
    return std::string(std::istreambuf_iterator<char>(in), {}).find(text) != std::string::npos;
  };
  CHECK(testing::waitUntil([&] { return logged("mapper: continuing from " + state); }, step, 30s));
  // And it maps on.
  CHECK(testing::waitUntil([&] { return seen.nodes > resumed_nodes && seen.nodes > checkpoint_nodes; }, step, 60s));

  procman.signal(SIGINT);
  CHECK(procman.waitFor(30s) == 0);
  std::filesystem::remove_all(dir);
}

}  // namespace cairn
