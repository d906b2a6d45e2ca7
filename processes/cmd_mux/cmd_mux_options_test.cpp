#include "cmd_mux_process_options.h"

#include "testing/catch.h"

namespace cairn::cmd_mux {

TEST_CASE("configs/cmd_mux.yaml sets every key and matches the defaults") {
  const auto loaded = options::loadFile<CmdMuxProcessOptions>("configs/cmd_mux.yaml");
  CHECK(options::toYaml(loaded) == options::toYaml(CmdMuxProcessOptions{}));
  REQUIRE(loaded.mux.inputs.size() == 2);
  CHECK(loaded.mux.inputs[0].priority > loaded.mux.inputs[1].priority);  // teleop over the planner
}

TEST_CASE("bad mux options stop with the key named") {
  const std::string good = "output_channel: CMD_VEL\nupdate_rate_hz: 50\n";
  CHECK_THROWS_WITH(options::loadString<CmdMuxProcessOptions>(good + "inputs: []\nextra: 1\n"), Catch::Contains("extra: unknown key"));
  CHECK_THROWS_WITH(options::loadString<CmdMuxProcessOptions>(good + "inputs: []\n"), Catch::Contains("at least one input"));
  CHECK_THROWS_WITH(
      options::loadString<CmdMuxProcessOptions>(good + "inputs: [{name: a, channel: X, priority: 1, timeout_s: 0.5, lock: 1}]\n"),
      Catch::Contains("inputs[0].lock: unknown key"));
  CHECK_THROWS_WITH(
      options::loadString<CmdMuxProcessOptions>(good + "inputs: [{name: a, channel: CMD_VEL, priority: 1, timeout_s: 0.5}]\n"),
      Catch::Contains("listens on the output channel"));
}

}  // namespace cairn::cmd_mux
