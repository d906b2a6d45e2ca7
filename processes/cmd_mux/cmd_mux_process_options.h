#pragma once

// cairn-cmd-mux's options (configs/cmd_mux.yaml): the output channel, how often stale
// inputs are released, and the inputs with their priorities and timeouts.

#include <string>

#include "planning/cmd_mux.h"
#include "core/options.h"

namespace cairn::cmd_mux {

struct CmdMuxProcessOptions {
  std::string output_channel = "CMD_VEL";
  double update_rate_hz = 50.0;  // how often silent inputs are released (a few per shortest timeout)
  planning::CmdMuxOptions mux{{{"teleop", "CMD_VEL_TELEOP", 100, 0.5}, {"nav", "CMD_VEL_NAV", 10, 0.5}}};
  template <class V> void visit(V& v) {
    v("output_channel", output_channel);
    v("update_rate_hz", update_rate_hz, options::Range(1.0, 1000.0));
    v("inputs", mux.inputs);
  }
  bool isValid(std::string* error) const {
    if (!mux.isValid(error)) return false;
    for (const auto& input : mux.inputs) {
      if (input.channel == output_channel) {
        if (error) *error = "inputs: '" + input.name + "' listens on the output channel " + output_channel;
        return false;
      }
    }
    return true;
  }
};

}  // namespace cairn::cmd_mux
