#include "dashboard_node.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include <spdlog/spdlog.h>

#include "browser_commands.h"
#include "dashboard_access.h"
#include "bus/grid_conversion.h"
#include "bus/msg_conversion.h"
#include "cairn/goal_t.hpp"
#include "cairn/occupancy_grid_t.hpp"
#include "cairn/pm_sheriff_command_t.hpp"
#include "frames.h"
#include "web/web_server.h"

namespace cairn::dashboard {
namespace {

// Everything the dashboard keeps between messages; touched on the main thread only.
struct State {
  explicit State(const DashboardOptions& o) : tiles(o.tile_size) {}
  std::unique_ptr<web::WebServer> server;
  ChannelMeter meter;
  MapTiles tiles;
  std::map<std::string, Utime> last_sent;
  std::map<std::string, cairn::pm_deputy_info_t> deputies;
  std::map<std::string, cairn::process_status_t> statuses;
  long bad_requests = 0;

  // True at most rate_hz times a second per key.
  bool due(const std::string& key, Utime now, double rate_hz) {
    Utime& last = last_sent[key];
    if (now - last < secondsToUtime(1.0 / rate_hz)) return false;
    last = now;
    return true;
  }
  void send(const std::string& sticky_key, const std::string& frame) {
    server->setSticky(sticky_key, frame);
    server->broadcast(frame);
  }
};

void onMap(bus::Runtime& rt, State& state, const cairn::occupancy_grid_t& msg) {
  std::vector<int8_t> cells;
  std::string error;
  if (!bus::gridCells(msg, &cells, &error)) {
    rt.bus().countDropped("MAP", error);
    return;
  }
  bool geometry_changed = false;
  const GridGeometry g{msg.width, msg.height, msg.resolution_m, msg.origin_x_m, msg.origin_y_m};
  const auto changed = state.tiles.update(g, cells, &geometry_changed);
  if (geometry_changed) state.send("map_info", mapInfoFrame(g, state.tiles.tileSize()));
  for (const Tile& tile : changed) state.send("tile:" + std::to_string(tile.tx) + ":" + std::to_string(tile.ty), tileFrame(tile));
}

void handleRequests(bus::Runtime& rt, State& state) {
  for (const web::Incoming& incoming : state.server->takeIncoming()) {
    std::string error;
    const auto request = incoming.authorized ? parseBrowserRequest(incoming.text, &error) : std::nullopt;
    if (!incoming.authorized) error = "the session has no token";
    if (!request) {
      if (++state.bad_requests <= 3) spdlog::warn("dashboard: dropped a browser message: {}", error);
      continue;
    }
    if (const auto* goal = std::get_if<GoalRequest>(&*request)) {
      cairn::goal_t msg{};
      msg.utime = rt.now();
      msg.frame_id = "map";
      msg.x_m = goal->x_m;
      msg.y_m = goal->y_m;
      msg.tolerance_m = 0.2;
      rt.bus().publish("GOAL", msg);
    } else if (const auto* pose = std::get_if<InitialPoseRequest>(&*request)) {
      rt.bus().publish("INITIAL_POSE", bus::toStampedMsg(rt.now(), "map", "base_link", Pose2(pose->x_m, pose->y_m, pose->yaw_rad)));
    } else if (const auto* sheriff = std::get_if<SheriffRequest>(&*request)) {
      cairn::pm_sheriff_command_t msg;
      msg.utime = rt.now();
      msg.origin = "dashboard";
      msg.command = sheriff->command;
      rt.bus().publish("PM_SHERIFF_COMMAND", msg);
    }
  }
}

}  // namespace

void attachDashboard(bus::Runtime& rt, const DashboardOptions& options) {
  auto state = std::make_shared<State>(options);
  const char* token_env = std::getenv("CAIRN_DASHBOARD_TOKEN");
  const Access access = resolveAccess(options, token_env ? token_env : "");
  state->server = std::make_unique<web::WebServer>(access.web);
  state->server->start();
  if (access.token_source != "config" && access.token_source != "environment") {
    writeTokenFile(access.token_source, access.token);
    // A person at a terminal gets the link; a log (procman's pipe) does not.
    if (isatty(STDERR_FILENO)) {
      std::fprintf(stderr, "open http://%s:%d/?token=%s\n", options.bind_address.c_str(), state->server->port(),
                   access.token.c_str());
    }
  }
  // The token itself stays out of the log (procman keeps every line of it).
  spdlog::info("dashboard: http://{}:{}/ ({}; control needs ?token=, from the {}{})", options.bind_address,
               state->server->port(), access.web.stream_needs_token ? "view and control need the token" : "view open on this machine",
               access.token_source == "config" || access.token_source == "environment" ? "" : "file ", access.token_source);

  rt.bus().subscribeRaw(".*", [&rt, state](const bus::RawMessage& raw) { state->meter.add(raw.channel, rt.now(), raw.size); });
  rt.bus().subscribe<cairn::laser_scan_t>("LIDAR_SCAN", [&rt, state, options](const cairn::laser_scan_t& msg) {
    if (state->due("scan", rt.now(), options.max_scan_rate_hz)) state->send("scan", scanFrame(msg));
  });
  for (const std::string channel : {"POSE_MAP", "POSE_ODOM", "POSE_LOCALIZED", "GROUND_TRUTH"}) {
    rt.bus().subscribe<cairn::pose2_stamped_t>(channel, [&rt, state, options, channel](const cairn::pose2_stamped_t& msg) {
      if (state->due(channel, rt.now(), options.max_pose_rate_hz)) state->send("pose:" + channel, poseFrame(channel, msg));
    });
  }
  rt.bus().subscribe<cairn::path_t>("PATH", [state](const cairn::path_t& msg) { state->send("path:PATH", pathFrame("PATH", msg)); });
  rt.bus().subscribe<cairn::trajectory_t>("TRAJECTORY", [state](const cairn::trajectory_t& msg) {
    state->send("path:TRAJECTORY", pathFrame("TRAJECTORY", msg));
  });
  rt.bus().subscribe<cairn::occupancy_grid_t>("MAP", [&rt, state](const cairn::occupancy_grid_t& msg) { onMap(rt, *state, msg); });
  rt.bus().subscribe<cairn::pm_deputy_info_t>("PM_DEPUTY_INFO", [state](const cairn::pm_deputy_info_t& msg) { state->deputies[msg.host] = msg; });
  rt.bus().subscribe<cairn::process_status_t>("STATUS_.*", [state](const cairn::process_status_t& msg) { state->statuses[msg.name] = msg; });

  rt.bus().subscribe<cairn::fusion_status_t>("FUSION_STATUS", [state](const cairn::fusion_status_t& msg) {
    state->send("fusion", fusionFrame(msg));
  });
  rt.bus().subscribe<cairn::slam_status_t>("SLAM_STATUS", [state](const cairn::slam_status_t& msg) {
    state->send("slam", slamFrame(msg));
  });
  rt.every(0.05, [&rt, state] { handleRequests(rt, *state); });
  rt.every(1.0, [&rt, state] {
    state->send("channels", channelsFrame(state->meter.rows(rt.now())));
    std::vector<cairn::pm_deputy_info_t> deputies;
    for (const auto& [host, info] : state->deputies) deputies.push_back(info);
    state->send("processes", processesFrame(deputies));
    std::vector<cairn::process_status_t> statuses;
    for (const auto& [name, status] : state->statuses) statuses.push_back(status);
    state->send("status", statusFrame(statuses));
    const auto stats = state->server->stats();
    rt.setState("clients " + std::to_string(stats.clients) + ", frames sent " + std::to_string(stats.frames_sent) +
                ", dropped " + std::to_string(stats.frames_dropped) + ", bad requests " + std::to_string(state->bad_requests));
  });
  rt.onShutdown([state] { state->server->stop(); });
}

}  // namespace cairn::dashboard
