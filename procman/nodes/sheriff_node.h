#pragma once

// Wires a Sheriff to the bus and to a console: PM_ORDERS out (1 Hz and on change),
// PM_DEPUTY_INFO in; actions from PM_SHERIFF_COMMAND (the dashboard); commands from
// stdin or a script:
//   start|stop|restart NAME|GROUP|all, wait running|stopped NAME|GROUP|all [TIMEOUT_S],
//   status, quit
// A script that fails a wait ends the process with exit code 1.

#include <memory>
#include <string>

#include "bus/runtime.h"
#include "control/sheriff.h"

namespace cairn::procman {

struct SheriffConsoleOptions {
  std::string script_path;   // run these commands in order, then keep going
  bool read_stdin = true;
  bool quit_after_script = false;
};

void attachSheriff(bus::Runtime& rt, std::shared_ptr<Sheriff> sheriff, const SheriffConsoleOptions& console);

}  // namespace cairn::procman
