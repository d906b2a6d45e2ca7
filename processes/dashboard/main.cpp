// cairn-dashboard: the map, scans, poses, paths, channels and processes in a browser,
// over HTTP and a WebSocket on one port.

#include "bus/runtime.h"
#include "dashboard_node.h"

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "dashboard", "the map, scans, poses, plots, channels and processes in a browser, over HTTP and a WebSocket on one port",
    {"every channel"},
    {"GOAL", "INITIAL_POSE", "CMD_VEL (teleop)", "PM_SHERIFF_COMMAND"},
    cairn::bus::kLiveOnly};

int main(int argc, char** argv) {
  int port = -1;
  return cairn::bus::runProcess(
      argc, argv, kInfo,
      [&port](cairn::bus::Runtime& rt) {
        auto options = rt.loadOptions<cairn::dashboard::DashboardOptions>();
        if (port >= 0) options.port = port;
        cairn::dashboard::attachDashboard(rt, options);
      },
      [&port](CLI::App& app) { app.add_option("--port", port, "overrides the config's port (0: any free port)"); });
}
