#pragma once

#include <string>
#include <vector>

#include "core/options.h"

namespace cairn::dashboard {

// Manual driving from the page: what the arrow keys and the pad send on `channel`. There
// is no command multiplexer yet: on CMD_VEL it competes with an active planner.
struct TeleopOptions {
  std::string channel = "CMD_VEL";
  double max_speed_mps = 0.3;
  double max_yaw_rate_radps = 1.0;
  // A session that drove and then went silent this long gets one stop from the server
  // (the page sends at 20 Hz while a key is held and a stop on release).
  double timeout_s = 0.3;
  template <class V> void visit(V& v) {
    v("channel", channel);
    v("max_speed_mps", max_speed_mps, options::Range(0.01, 5.0));
    v("max_yaw_rate_radps", max_yaw_rate_radps, options::Range(0.01, 10.0));
    v("timeout_s", timeout_s, options::Range(0.05, 5.0));
  }
};

// LCM logs played back in the browser, one per page, never onto the live bus.
struct PlaybackOptions {
  std::string logs_dir = "logs";  // listed for the page; any other path needs typing in
  int max_sessions = 4;
  template <class V> void visit(V& v) {
    v("logs_dir", logs_dir);
    v("max_sessions", max_sessions, options::Range(1, 64));
  }
};

struct DashboardOptions {
  std::string bind_address = "127.0.0.1";
  int port = 8080;
  // The page; the server refuses to start when a file it references is missing.
  std::string static_dir = "processes/dashboard/web";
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
  double goal_tolerance_m = 0.2;
  std::string logger_command = "logger";  // the procman command behind the record button
  int max_plot_series = 8;                // per page
  // A grid (MAP, COSTMAP) is kept as cells and as tile frames for pages that join later:
  // about 3 bytes a cell (heaptrack, the soak's 1 M-cell map: 1.9 MB of tile frames, 1 MB
  // of cells), 2 more while a message is decoded. A larger grid is dropped (counted on
  // STATUS_DASHBOARD), so no message makes the dashboard hold more than ~300 MB for one
  // grid. 64 M cells: 400 m x 400 m at 0.05 m (MIT Killian, 261 m x 229 m, is 24 M).
  long max_map_cells = 64'000'000;
  TeleopOptions teleop;
  PlaybackOptions playback;
  template <class V> void visit(V& v) {
    v("bind_address", bind_address);
    v("port", port, options::Range(0, 65535));
    v("static_dir", static_dir);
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
    v("goal_tolerance_m", goal_tolerance_m, options::Range(0.01, 10.0));
    v("logger_command", logger_command);
    v("max_plot_series", max_plot_series, options::Range(1, 64));
    v("max_map_cells", max_map_cells, options::Range(1L, 1L << 31));
    v("teleop", teleop);
    v("playback", playback);
  }
};

}  // namespace cairn::dashboard
