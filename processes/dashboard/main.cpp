// cairn-dashboard: the map, scans, poses, paths, channels and processes in a browser,
// over HTTP and a WebSocket on one port.

#include "bus/runtime.h"
#include "dashboard_node.h"

int main(int argc, char** argv) {
  int port = -1;
  return cairn::bus::runProcess(
      argc, argv, "dashboard",
      [&port](cairn::bus::Runtime& rt) {
        auto options = rt.loadOptions<cairn::dashboard::DashboardOptions>();
        if (port >= 0) options.port = port;
        cairn::dashboard::attachDashboard(rt, options);
      },
      [&port](CLI::App& app) { app.add_option("--port", port, "overrides the config's port (0: any free port)"); });
}
