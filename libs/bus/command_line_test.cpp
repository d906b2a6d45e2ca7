#include "bus/command_line.h"

#include <vector>

#include "testing/catch.h"

namespace cairn::bus {
namespace {

// Parses args with the standard flags of `info`; the CLI11 error message, or "" when accepted.
std::string parse(const ProcessInfo& info, std::vector<std::string> args, ProcessFlags* flags) {
  CLI::App app{helpText(info), "cairn-" + info.program};
  addStandardFlags(app, info, *flags);
  args.insert(args.begin(), "cairn-" + info.program);
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("help names the program, what it does and its channels in and out") {
  const ProcessInfo info{"camera-sim", "a simulated camera", {"CMD_VEL"}, {"CAMERA_IMAGE", "GROUND_TRUTH"}, kGenerates};
  const std::string text = helpText(info);
  CHECK(text.find("cairn-camera-sim: a simulated camera\n") == 0);
  CHECK(text.find("channels in:  CMD_VEL\n") != std::string::npos);
  CHECK(text.find("channels out: CAMERA_IMAGE, GROUND_TRUTH, STATUS_CAMERA_SIM (1 Hz)\n") != std::string::npos);
  CHECK(text.find("--duration S") != std::string::npos);
  CHECK(text.find("--offline") == std::string::npos);
  CHECK(statusChannelOf("feature-extractor") == "STATUS_FEATURE_EXTRACTOR");
}

TEST_CASE("a process is offered only the flags of the modes it has") {
  ProcessFlags flags;
  const ProcessInfo live{"lidar-driver", "a lidar", {}, {"LIDAR_SCAN"}, kLiveOnly};
  CHECK(parse(live, {"--lcm-url", "udpm://239.255.76.67:7667?ttl=0", "--name", "front"}, &flags).empty());
  CHECK(flags.name == "front");
  CHECK(parse(live, {"--offline", "/dev/null"}, &flags).find("--offline") != std::string::npos);
  CHECK(parse(live, {"-o", "out.lcmlog"}, &flags).find("-o") != std::string::npos);
  CHECK(parse(live, {"--duration", "5"}, &flags).find("--duration") != std::string::npos);

  ProcessFlags source_flags;
  const ProcessInfo source{"camera-sim", "a camera", {}, {"CAMERA_IMAGE"}, kGenerates};
  CHECK(parse(source, {"--duration", "5", "-o", "out.lcmlog"}, &source_flags).empty());
  CHECK(source_flags.duration_s == 5.0);
  CHECK_FALSE(parse(source, {"--copy-input"}, &source_flags).empty());

  ProcessFlags node_flags;
  const ProcessInfo node{"mapper", "a mapper", {"LIDAR_SCAN"}, {"MAP"}};
  CHECK(parse(node, {"--offline", "/dev/null", "-o", "out.lcmlog", "--copy-input"}, &node_flags).empty());
  CHECK(node_flags.copy_input);
  CHECK_FALSE(parse(node, {"--duration", "5"}, &node_flags).empty());

  ProcessFlags deputy_flags;
  const ProcessInfo no_config{"deputy", "runs commands", {"PM_ORDERS"}, {}, kLiveOnly, /*config=*/false};
  CHECK_FALSE(parse(no_config, {"--config", "/dev/null"}, &deputy_flags).empty());
}

}  // namespace cairn::bus
