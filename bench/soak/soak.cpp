// cairn-bench-soak: the robot deployment for a long time under faults. The device
// emulator (with garbage and flipped bits on every line) feeds the drivers, fusion, the
// mapper (checkpointing and resuming its state), the dashboard and the logger, all under
// procman; this program publishes a steady load on channels of its own (load_messages.h:
// small commands, scans and a large grid, each message numbered) and SIGKILLs one process
// every minute, in turn. Afterwards it reads the logger's log and reports, per load
// channel, exactly which messages the log lacks (load_ledger.h); per channel of the stack,
// the publishers' own counters against what was recorded (approximate); restarts, RSS over
// time, and whether the map continued after each mapper kill. Table on stdout, JSON in --out.

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "cairn/pm_deputy_info_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/slam_status_t.hpp"
#include "core/time.h"
#include "load_messages.h"
#include "soak_report.h"
#include "support/process.h"

namespace cairn::soak {
namespace {

struct Options {
  double duration_s = 1800.0;
  double kill_every_s = 60.0;
  double warmup_s = 300.0;
  double rate_hz = 1000.0;
  double scan_rate_hz = 20.0;
  double grid_rate_hz = 1.0;
  double checkpoint_every_s = 10.0;
  std::vector<std::string> victims{"mapper", "fusion", "lidar", "base", "imu", "dashboard"};
  std::string out = "build/bench/soak";
  double fault_probability = 0.001;
  std::string logger = "cairn-logger";  // or lcm-logger, to compare
};

std::string deployment(const Options& o, const std::string& dir, const std::string& url) {
  const std::string bin = cairn::testing::binDir();
  const std::string common = "env: ['LCM_DEFAULT_URL=" + url + "', 'CAIRN_DASHBOARD_TOKEN=soak-token'], working_directory: " + cairn::testing::sourceDir() +
                             ", auto_start: true, restart: on_failure, depends_on: [], stop_timeout_s: 5.0}\n";
  const auto command = [&](const std::string& name, const std::string& exec) {
    return "  - {name: " + name + ", host: local, group: soak, exec: '" + exec + "', " + common;
  };
  std::ofstream(dir + "/emulator.yaml") << "extends: " << cairn::testing::sourceDir() << "/configs/drivers/emulator.yaml\n"
                                        << "faults: {garbage_probability: " << o.fault_probability
                                        << ", bit_flip_probability: " << o.fault_probability << ", seed: 7}\n";
  const std::string state = dir + "/mapper.state";
  std::string text = "name: soak\nhosts: [local]\ncommands:\n";
  // The device links in this run's folder, so that nothing else on the machine shares them.
  text += command("emulator", bin + "/cairn-device-emulator --config " + dir + "/emulator.yaml --link-dir " + dir + "/dev");
  for (const std::string d : {"lidar", "base", "imu", "gps"}) {
    std::ofstream(dir + "/" + d + ".yaml") << "extends: " << cairn::testing::sourceDir() << "/configs/drivers/" << d
                                           << "_emulated.yaml\ndriver: {serial: {device: " << dir << "/dev/" << d << "}}\n";
    text += command(d, bin + "/cairn-" + d + "-driver --config " + dir + "/" + d + ".yaml");
  }
  text += command("fusion", bin + "/cairn-fusion --config configs/fusion.yaml");
  text += command("mapper", bin + "/cairn-mapper --config configs/mapper/sim.yaml --save-state " + state +
                                " --load-state " + state + " --checkpoint-every " + std::to_string(o.checkpoint_every_s));
  text += command("dashboard", bin + "/cairn-dashboard --config configs/dashboard.yaml --port 0");
  const std::string logger = o.logger == "lcm-logger" ? o.logger : bin + "/cairn-logger";
  text += command("logger", logger + " -q -f " + dir + "/soak.lcmlog");
  std::ofstream(dir + "/soak.yaml") << text;
  return dir + "/soak.yaml";
}

}  // namespace
}  // namespace cairn::soak

int main(int argc, char** argv) {
  using namespace cairn;
  soak::Options o;
  CLI::App app{"cairn-bench-soak: the robot deployment for a long time, one process killed every minute"};
  app.add_option("--duration-s", o.duration_s, "how long to run")->check(CLI::PositiveNumber);
  app.add_option("--kill-every-s", o.kill_every_s, "SIGKILL the next victim this often")->check(CLI::PositiveNumber);
  app.add_option("--warmup-s", o.warmup_s, "RSS growth is measured from here")->check(CLI::NonNegativeNumber);
  app.add_option("--rate-hz", o.rate_hz, "load messages per second on SOAK_LOAD (twist_command_t)")->check(CLI::PositiveNumber);
  app.add_option("--scan-rate-hz", o.scan_rate_hz, "and on SOAK_LOAD_SCAN (laser_scan_t, 0: none)")->check(CLI::NonNegativeNumber);
  app.add_option("--grid-rate-hz", o.grid_rate_hz, "and on SOAK_LOAD_GRID (occupancy_grid_t, 0: none)")->check(CLI::NonNegativeNumber);
  app.add_option("--checkpoint-every-s", o.checkpoint_every_s, "the mapper's --checkpoint-every");
  app.add_option("--victims", o.victims, "processes killed in turn");
  app.add_option("--fault-probability", o.fault_probability, "per byte: garbage and bit flips on the device lines");
  app.add_option("--logger", o.logger, "the deployment's logger (cairn-logger) or lcm-logger, to compare")
      ->check(CLI::IsMember({"cairn-logger", "lcm-logger"}));
  app.add_option("--out", o.out, "folder for the deployment, logs, log file and soak.json");
  CLI11_PARSE(app, argc, argv);

  const std::string dir = std::filesystem::absolute(o.out).string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/logs");
  const std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + getpid() % 20000) + "?ttl=0";
  const std::string file = soak::deployment(o, dir, url);
  cairn::testing::ChildProcess procman({cairn::testing::binDir() + "/cairn-procman", "up", file, "--lcm-url", url, "--no-stdin",
                                        "--log-dir", dir + "/logs"},
                                       dir + "/procman.log");
  // The load goes through the same LCM settings procman gives its commands.
  bus::LcmBus bus(url + "&recv_buf_size=8388608");
  soak::Live live;
  bus.subscribe<pm_deputy_info_t>("PM_DEPUTY_INFO", [&](const pm_deputy_info_t& msg) { live.onDeputy(wallUtime(), msg); });

  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  // The load starts once procman reports the logger running, so that every message of it
  // can be looked for in the log; whatever is sent before the logger subscribes is listed
  // apart (the numbers below the first logged one).
  while (live.pidOf("logger") <= 0 && elapsed() < 60.0) bus.handle(10);
  const double load_start = elapsed();
  std::vector<soak::LoadChannel> load{{soak::kLoadTwist, o.rate_hz}, {soak::kLoadScan, o.scan_rate_hz}, {soak::kLoadGrid, o.grid_rate_hz}};
  std::map<std::string, int64_t> load_sent;
  size_t next_victim = 0;
  double next_kill = o.kill_every_s;
  double next_report = 60.0;
  while (elapsed() < o.duration_s) {
    // Paced: as many load messages as are due by now on each channel, then the bus.
    for (const soak::LoadChannel& c : load) {
      const int64_t due = static_cast<int64_t>((elapsed() - load_start) * c.rate_hz);
      for (int64_t& n = load_sent[c.channel]; n < due; ++n) {
        const std::vector<uint8_t> bytes = soak::encodeLoad(c.channel, n, wallUtime());
        bus.publishRaw(c.channel, bytes.data(), static_cast<int>(bytes.size()));
      }
    }
    bus.handle(1);
    if (elapsed() >= next_kill) {
      next_kill += o.kill_every_s;
      const std::string victim = o.victims[next_victim++ % o.victims.size()];
      const int pid = live.pidOf(victim);
      if (pid > 0 && ::kill(pid, SIGKILL) == 0) live.onKill(wallUtime(), victim);
    }
    if (elapsed() >= next_report) {
      next_report += 60.0;
      std::fprintf(stderr, "soak: %.0f of %.0f s, %ld load messages, %zu kills\n", elapsed(), o.duration_s,
                   static_cast<long>(load_sent[soak::kLoadTwist]), live.kills().size());
    }
  }
  // Let the last messages land, then stop everything the usual way.
  const auto settle = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (std::chrono::steady_clock::now() < settle) bus.handle(10);
  procman.signal(SIGINT);
  procman.waitFor(std::chrono::seconds(60));

  const soak::Report report = soak::analyze(dir + "/soak.lcmlog", live, load_sent, o.warmup_s, wallUtime(), o.checkpoint_every_s);
  soak::print(report);
  std::ofstream(dir + "/soak.json") << soak::toJson(report).dump(2) << "\n";
  return report.ok() ? 0 : 1;
}
