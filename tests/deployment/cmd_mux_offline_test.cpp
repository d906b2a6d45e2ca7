// cairn-cmd-mux offline over a log written here: the planner (CMD_VEL_NAV, 20 Hz for 3 s)
// overridden by a half-second of teleop (CMD_VEL_TELEOP) and its release stop; the
// output CMD_VEL and the holder in STATUS_CMD_MUX, and two runs byte-identical.

#include <filesystem>
#include <fstream>
#include <iterator>

#include "bus/log_file.h"
#include "cairn/process_status_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "support/log_messages.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

constexpr Utime kT0 = 1'700'000'000'000'000;
Utime at(int ms) { return kT0 + static_cast<Utime>(ms) * 1000; }

void writeCommand(bus::LogWriter& writer, int ms, const std::string& channel, double vx, double yaw_rate) {
  cairn::twist_command_t msg{};
  msg.utime = at(ms);
  msg.vx_mps = vx;
  msg.yaw_rate_radps = yaw_rate;
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  writer.write(msg.utime, channel, bytes.data(), bytes.size());
}

void writeInput(const std::string& path) {
  bus::LogWriter writer(path);
  for (int ms = 0; ms < 3000; ms += 50) {
    writeCommand(writer, ms, "CMD_VEL_NAV", 0.4, 0.1);
    if (ms >= 1000 && ms <= 1500) writeCommand(writer, ms + 5, "CMD_VEL_TELEOP", -0.2, 0.5);
    if (ms == 1550) writeCommand(writer, ms + 5, "CMD_VEL_TELEOP", 0.0, 0.0);  // the key released
  }
  writeCommand(writer, 4000, "UNRELATED", 0.0, 0.0);       // the log's time goes on after the planner stopped
  writer.flush();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("cairn-cmd-mux offline: teleop overrides the planner, its stop holds, the planner has it back, silence stops") {
  const std::string dir = testing::tempPath("cmd_mux", "offline");
  std::filesystem::create_directories(dir);
  const std::string input = dir + "/in.lcmlog";
  writeInput(input);
  for (const char* run : {"a", "b"}) {
    const int code = testing::runToEnd({testing::binDir() + "/cairn-cmd-mux", "--config", "configs/cmd_mux.yaml",
                                        "--offline", input, "-o", dir + "/out_" + run + ".lcmlog"},
                                       dir + "/console.txt", 60s);
    REQUIRE(code == 0);
  }
  const std::string output = dir + "/out_a.lcmlog";
  CHECK(readFile(output) == readFile(dir + "/out_b.lcmlog"));

  std::string unexpected;
  int nav_before = 0, teleop = 0, teleop_stop = 0, nav_after = 0, stops_after = 0, other = 0;
  for (const auto& cmd : testing::logMessages<cairn::twist_command_t>(output, "CMD_VEL")) {
    const bool nav = cmd.vx_mps == 0.4 && cmd.yaw_rate_radps == 0.1;
    const bool zero = cmd.vx_mps == 0.0 && cmd.yaw_rate_radps == 0.0;
    if (nav && cmd.utime <= at(1000)) ++nav_before;  // teleop starts at 1005 ms
    else if (cmd.vx_mps == -0.2 && cmd.utime >= at(1000) && cmd.utime <= at(1505)) ++teleop;
    else if (zero && cmd.utime == at(1555)) ++teleop_stop;
    // teleop's 0.5 s timeout runs out after 2055 ms: the planner's 2100 ms command is the first back
    else if (nav && cmd.utime >= at(2100) && cmd.utime < at(3000)) ++nav_after;
    // the planner's last command was at 2950 ms: after 3450 ms one stop
    else if (zero && cmd.utime > at(3450) && cmd.utime < at(3500)) ++stops_after;
    else {
      ++other;
      unexpected += std::to_string((cmd.utime - kT0) / 1000) + " ms: " + std::to_string(cmd.vx_mps) + ", " +
                    std::to_string(cmd.yaw_rate_radps) + "; ";
    }
  }
  CHECK(nav_before == 21);
  CHECK(teleop == 11);
  CHECK(teleop_stop == 1);
  CHECK(nav_after == 18);
  CHECK(stops_after == 1);
  INFO("unexpected commands: " << unexpected);
  CHECK(other == 0);

  std::vector<std::string> holders;
  for (const auto& status : testing::logMessages<cairn::process_status_t>(output, "STATUS_CMD_MUX")) {
    if (holders.empty() || holders.back() != status.state) holders.push_back(status.state);
  }
  if (!holders.empty() && holders.front() == "idle") holders.erase(holders.begin());
  if (!holders.empty() && holders.back() == "stopped") holders.pop_back();  // the runtime's last heartbeat
  CHECK(holders == std::vector<std::string>{"nav", "teleop", "nav", "idle"});
  std::filesystem::remove_all(dir);
}

}  // namespace cairn
