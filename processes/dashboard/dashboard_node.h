#pragma once

#include <string>
#include <vector>

#include "bus/runtime.h"
#include "core/options.h"

namespace cairn::dashboard {

struct DashboardOptions {
  std::string bind_address = "127.0.0.1";
  int port = 8080;
  std::string static_dir = "processes/dashboard/web";
  std::string msgpack_js = "processes/dashboard/web/node_modules/@msgpack/msgpack/dist.umd/msgpack.min.js";
  double max_scan_rate_hz = 10.0;
  double max_pose_rate_hz = 20.0;
  int tile_size = 64;
  int max_queued_frames = 64;
  int max_message_bytes = 65536;
  // Needed for every action (dashboard_access.h): from here, else $CAIRN_DASHBOARD_TOKEN,
  // else generated and written to token_file.
  std::string token;
  std::string token_file = "logs/dashboard.token";
  std::vector<std::string> allowed_hosts;    // Host names beyond the loopback ones
  std::vector<std::string> allowed_origins;  // pages of other origins that may connect
  double idle_timeout_s = 30.0;
  int max_clients = 32;
  template <class V> void visit(V& v) {
    v("bind_address", bind_address);
    v("port", port, options::Range(0, 65535));
    v("static_dir", static_dir);
    v("msgpack_js", msgpack_js);
    v("max_scan_rate_hz", max_scan_rate_hz, options::Range(0.1, 100.0));
    v("max_pose_rate_hz", max_pose_rate_hz, options::Range(0.1, 200.0));
    v("tile_size", tile_size, options::Range(8, 1024));
    v("max_queued_frames", max_queued_frames, options::Range(2, 10000));
    v("max_message_bytes", max_message_bytes, options::Range(256, 1 << 24));
    v("token", token);
    v("token_file", token_file);
    v("allowed_hosts", allowed_hosts);
    v("allowed_origins", allowed_origins);
    v("idle_timeout_s", idle_timeout_s, options::Range(1.0, 3600.0));
    v("max_clients", max_clients, options::Range(1, 1000));
  }
};

// Serves the page and wires every channel it shows; browser requests become GOAL,
// INITIAL_POSE and PM_SHERIFF_COMMAND messages.
void attachDashboard(bus::Runtime& rt, const DashboardOptions& options);

}  // namespace cairn::dashboard
