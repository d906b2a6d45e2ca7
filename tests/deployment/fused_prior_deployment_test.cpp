// The mapper of the default deployment (configs/procman/sim.yaml, configs/mapper/sim_fused.yaml)
// takes its motion prior from fusion's ODOM_ESTIMATE, not from the wheels: its status says so
// and counts the priors and the scans predicted with them. With fusion frozen (SIGSTOP) the
// prior falls silent, the status says so and scans are placed by scan matching alone; with
// fusion back (SIGCONT) the prior flows again and the mapper uses it again.

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <set>

#include "bus/lcm_bus.h"
#include "cairn/process_status_t.hpp"
#include "control/deployment.h"
#include "sim_deployment.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

// The mapper's prior as its status line reports it.
struct Prior {
  bool reported = false;
  long poses = 0, scans_with = 0, scans = 0;
  bool silent = false;
  std::string state;
};

Prior parsePrior(const std::string& state) {
  Prior prior;
  prior.state = state;
  std::smatch m;
  if (std::regex_search(state, m, std::regex("prior ODOM_ESTIMATE: (\\d+) poses, (\\d+)/(\\d+) scans"))) {
    prior.reported = true;
    prior.poses = std::stol(m[1]);
    prior.scans_with = std::stol(m[2]);
    prior.scans = std::stol(m[3]);
  }
  prior.silent = state.find(", silent ") != std::string::npos;
  return prior;
}

const channel_status_t* channel(const process_status_t& status, const std::string& name) {
  for (const channel_status_t& c : status.channels) {
    if (c.channel == name) return &c;
  }
  return nullptr;
}

// Resumes a frozen process however the test ends, so procman can stop it.
struct Resume {
  pid_t pid = 0;
  ~Resume() {
    if (pid > 0) ::kill(pid, SIGCONT);
  }
};

}  // namespace

TEST_CASE("the default deployment's mapper takes its prior from fusion, and says when fusion stops") {
  const procman::Deployment deployment = procman::loadDeployment("configs/procman/sim.yaml");
  REQUIRE(deployment.find("mapper"));
  REQUIRE(deployment.find("mapper")->exec.find("configs/mapper/sim_fused.yaml") != std::string::npos);

  const std::string dir = testing::freshDir("fused_prior_deployment");
  const std::string file = testing::deploymentForTest("configs/procman/sim.yaml", dir, 0);
  const testing::DeploymentRun run = testing::upDeployment(file, dir, 43, "fused-prior-test-token");
  testing::ChildProcess& procman = *run.procman;
  bus::LcmBus bus(run.url);
  process_status_t mapper{}, fusion{};
  Prior prior;
  bus.subscribe<process_status_t>("STATUS_MAPPER", [&](const process_status_t& m) {
    mapper = m;
    prior = parsePrior(m.state);
  });
  bus.subscribe<process_status_t>("STATUS_FUSION", [&](const process_status_t& m) { fusion = m; });
  const auto pump = [&] { bus.handle(10); };

  // Fusion's estimate reaches the mapper and predicts its scans; the wheels' odometry does not.
  REQUIRE(testing::waitUntil([&] { return prior.reported && prior.poses > 50 && prior.scans_with >= 10 && fusion.pid > 0; },
                             pump, 90s));
  INFO("mapper: " << prior.state);
  CHECK_FALSE(prior.silent);
  const channel_status_t* estimate = channel(mapper, "ODOM_ESTIMATE");
  REQUIRE(estimate);
  CHECK(estimate->received >= prior.poses);
  CHECK(estimate->dropped == 0);
  CHECK(channel(mapper, "ODOM_WHEEL") == nullptr);
  CHECK(prior.scans - prior.scans_with < prior.scans / 4);  // the first scans may come before fusion's first estimate

  // Fusion frozen: the prior falls silent and new scans go without it.
  Resume resume{fusion.pid};
  REQUIRE(::kill(fusion.pid, SIGSTOP) == 0);
  REQUIRE(testing::waitUntil([&] { return prior.silent; }, pump, 20s));
  // Scans from the last half second before the silence still have the prior (extrapolated,
  // or waiting in the collator for it): the later ones not.
  Prior silent = prior;
  REQUIRE(testing::waitUntil([&] { return prior.scans >= silent.scans + 10; }, pump, 20s));
  silent = prior;
  REQUIRE(testing::waitUntil([&] { return prior.scans >= silent.scans + 10; }, pump, 20s));
  INFO("mapper with fusion frozen: " << prior.state);
  CHECK(prior.silent);
  CHECK(prior.poses == silent.poses);
  CHECK(prior.scans_with == silent.scans_with);

  // Fusion back: the prior flows again and predicts the scans again.
  REQUIRE(::kill(fusion.pid, SIGCONT) == 0);
  resume.pid = 0;
  const Prior frozen = prior;
  REQUIRE(testing::waitUntil([&] { return !prior.silent && prior.poses > frozen.poses && prior.scans_with >= frozen.scans_with + 10; },
                             pump, 30s));
  INFO("mapper with fusion back: " << prior.state);

  procman.signal(SIGINT);
  REQUIRE(procman.waitFor(60s).value_or(-1) == 0);
  std::filesystem::remove_all(dir);
}

}  // namespace cairn
