// cairn-cmd-mux: velocity command arbitration (libs/planning/cmd_mux.h), as ROS's
// twist_mux. Each input of configs/cmd_mux.yaml (teleop from the dashboard, the planner)
// has a priority and a timeout; the freshest-enough input of highest priority holds
// CMD_VEL, and a holder that goes silent with nobody below it gets one stop.
//   cairn-cmd-mux --config configs/cmd_mux.yaml [--offline IN.lcmlog -o OUT.lcmlog]
// Subscribes the inputs' channels (twist_command_t); publishes output_channel. The holder
// ("teleop", "nav", ... or "idle") is the state of its STATUS_CMD_MUX heartbeat, sent
// again at every change.

#include <memory>

#include <spdlog/spdlog.h>

#include "bus/runtime.h"
#include "cairn/twist_command_t.hpp"
#include "cmd_mux_process_options.h"
#include "planning/cmd_mux.h"

namespace cairn::cmd_mux {

struct State {
  CmdMuxProcessOptions options;
  planning::CmdMux mux;
  std::string reported = "idle";
};

void publish(bus::Runtime& rt, const State& state, const planning::Twist& cmd, Utime utime) {
  cairn::twist_command_t msg{};
  msg.utime = utime;
  msg.vx_mps = cmd.vx_mps;
  msg.yaw_rate_radps = cmd.yaw_rate_radps;
  rt.bus().publish(state.options.output_channel, msg);
}

void reportHolder(bus::Runtime& rt, State& state) {
  const std::string holder = state.mux.holderName();
  if (holder == state.reported) return;
  spdlog::info("cmd_mux: {} -> {}", state.reported, holder);
  state.reported = holder;
  rt.setState(holder);
  rt.publishStatus();
}

void attach(bus::Runtime& rt, const CmdMuxProcessOptions& options) {
  auto state = std::make_shared<State>(State{options, planning::CmdMux(options.mux)});
  rt.setState("idle");
  for (size_t i = 0; i < options.mux.inputs.size(); ++i) {
    const std::string channel = options.mux.inputs[i].channel;
    rt.bus().subscribe<cairn::twist_command_t>(channel, [&rt, state, i, channel](const cairn::twist_command_t& msg) {
      const int64_t rejected = state->mux.counts(i).rejected;
      const auto out = state->mux.onCommand(i, {msg.vx_mps, msg.yaw_rate_radps}, rt.now());
      if (out) publish(rt, *state, *out, msg.utime);  // its stamp, so latency counts from the source
      if (state->mux.counts(i).rejected > rejected) rt.bus().countDropped(channel, "not finite");
      reportHolder(rt, *state);
    });
  }
  rt.every(1.0 / options.update_rate_hz, [&rt, state] {
    if (const auto stop = state->mux.update(rt.now())) publish(rt, *state, *stop, rt.now());
    reportHolder(rt, *state);
  });
  rt.onShutdown([&rt, state] {
    // A mux that stops must not leave the base on its last command.
    if (state->mux.holder()) publish(rt, *state, planning::Twist{}, rt.now());
    for (size_t i = 0; i < state->options.mux.inputs.size(); ++i) {
      const auto& c = state->mux.counts(i);
      spdlog::info("cmd_mux: {} ({}): {} received, {} forwarded, {} overridden, {} not finite",
                   state->options.mux.inputs[i].name, state->options.mux.inputs[i].channel, c.received, c.forwarded,
                   c.overridden, c.rejected);
    }
    spdlog::info("cmd_mux: {} stops on release", state->mux.stops());
  });
}

}  // namespace cairn::cmd_mux

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "cmd-mux", "velocity commands arbitrated by priority and timeout (teleop over the planner), as twist_mux",
    {"CMD_VEL_TELEOP", "CMD_VEL_NAV"},
    {"CMD_VEL"}};

int main(int argc, char** argv) {
  return cairn::bus::runProcess(argc, argv, kInfo, [](cairn::bus::Runtime& rt) {
    cairn::cmd_mux::attach(rt, rt.loadOptions<cairn::cmd_mux::CmdMuxProcessOptions>());
  });
}
