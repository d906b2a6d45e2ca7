#include "dashboard_view.h"

#include <set>

#include "bus/grid_conversion.h"
#include "bus/lcm_schema.h"
#include "bus/msg_conversion.h"
#include "cairn/camera_markers_t.hpp"
#include "cairn/fusion_status_t.hpp"
#include "cairn/goal_t.hpp"
#include "cairn/laser_scan_t.hpp"
#include "cairn/path_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pm_orders_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/slam_status_t.hpp"
#include "cairn/sonar_ranges_t.hpp"
#include "cairn/trajectory_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "frames.h"
#include "table_frames.h"

namespace cairn::dashboard {
namespace {

// The cairn type of an encoded message, from its fingerprint.
std::string typeName(const void* data, int size) {
  if (size < 8) return "";
  const auto* bytes = static_cast<const uint8_t*>(data);
  uint64_t fingerprint = 0;
  for (int i = 0; i < 8; ++i) fingerprint = (fingerprint << 8) | bytes[i];
  const bus::LcmStruct* type = bus::LcmSchemas::cairn().byFingerprint(static_cast<int64_t>(fingerprint));
  return type ? type->name : "";
}

// Tables keyed by what a message names (a process, a host, a frame) keep at most as many
// entries as the bus keeps channels: a publisher inventing names cannot grow them.
template <class Map, class Value> bool putBounded(Map& map, const std::string& key, const Value& value) {
  const auto it = map.find(key);
  if (it == map.end() && map.size() >= ChannelMeter::kMaxChannels) return false;
  map[key] = value;
  return true;
}

}  // namespace

DashboardView::DashboardView(bus::Bus& bus, FrameSink& sink, PlotSampler& plots, FrameAlignment& alignment,
                             const DashboardOptions& options)
    : bus_(bus), sink_(sink), plots_(plots), alignment_(alignment), options_(options) {
  subscribe();
  if (!alignment_.fixedFrame().empty()) sink_.sticky("align", alignment_.frame());
}

void DashboardView::offer(const std::string& key, double rate_hz, std::string frame) {
  ++frames_offered_;
  Throttled& t = throttled_[key];
  rates_[key] = rate_hz;
  const auto now = Clock::now();
  if (now - t.last_sent >= std::chrono::duration<double>(1.0 / rate_hz)) {
    t.last_sent = now;
    t.pending.clear();
    sink_.sticky(key, frame);
  } else {
    t.pending = std::move(frame);
  }
}

void DashboardView::flush(bool force) {
  const auto now = Clock::now();
  for (auto& [key, t] : throttled_) {
    if (t.pending.empty()) continue;
    if (!force && now - t.last_sent < std::chrono::duration<double>(1.0 / rates_[key])) continue;
    t.last_sent = now;
    sink_.sticky(key, t.pending);
    t.pending.clear();
  }
  for (auto& [session, frame] : plots_.takeFrames()) sink_.sendTo(session, frame);
}

void DashboardView::onGrid(const std::string& channel, const cairn::occupancy_grid_t& msg) {
  if (static_cast<long>(msg.width) * msg.height > options_.max_map_cells) {
    bus_.countDropped(channel, "grid of " + std::to_string(static_cast<long>(msg.width) * msg.height) +
                                   " cells, beyond max_map_cells " + std::to_string(options_.max_map_cells));
    return;
  }
  std::vector<int8_t> cells;
  std::string error;
  if (!bus::gridCells(msg, &cells, &error)) {
    bus_.countDropped(channel, error);
    return;
  }
  auto tiles = tiles_.try_emplace(channel, options_.tile_size).first;
  bool geometry_changed = false;
  const GridGeometry g{msg.width, msg.height, msg.resolution_m, msg.origin_x_m, msg.origin_y_m};
  const auto changed = tiles->second.update(g, cells, &geometry_changed);
  if (geometry_changed) sink_.sticky("grid:" + channel, gridInfoFrame(channel, msg.frame_id, g, options_.tile_size));
  for (const Tile& tile : changed) {
    sink_.sticky("tile:" + channel + ":" + std::to_string(tile.tx) + ":" + std::to_string(tile.ty), tileFrame(channel, tile));
  }
}

void DashboardView::subscribe() {
  bus::Bus& bus = bus_;
  const DashboardOptions& o = options_;
  bus.subscribeRaw(".*", [this](const bus::RawMessage& raw) {
    meter_.add(raw.channel, bus_.now(), raw.size, typeName(raw.data, raw.size));
    plots_.onMessage(raw.channel, raw.recv_utime, raw.data, raw.size);
  });
  bus.subscribe<cairn::laser_scan_t>("LIDAR_SCAN", [this, o](const cairn::laser_scan_t& msg) {
    offer("scan", o.max_scan_rate_hz, scanFrame("LIDAR_SCAN", msg));
  });
  for (const std::string channel : {"POSE_MAP", "POSE_ODOM", "POSE_LOCALIZED", "GROUND_TRUTH"}) {
    bus.subscribe<cairn::pose2_stamped_t>(channel, [this, o, channel](const cairn::pose2_stamped_t& msg) {
      if (alignment_.add(channel, msg.frame_id, msg.utime, bus::fromMsg(msg))) sink_.sticky("align", alignment_.frame());
      offer("pose:" + channel, o.max_pose_rate_hz, poseFrame(channel, msg));
    });
  }
  bus.subscribe<cairn::path_t>("PATH", [this](const cairn::path_t& msg) { offer("path:PATH", 5.0, pathFrame("PATH", msg)); });
  bus.subscribe<cairn::trajectory_t>("TRAJECTORY", [this](const cairn::trajectory_t& msg) {
    offer("path:TRAJECTORY", 2.0, pathFrame("TRAJECTORY", msg));
  });
  for (const std::string channel : {"MAP", "COSTMAP"}) {
    bus.subscribe<cairn::occupancy_grid_t>(channel, [this, channel](const cairn::occupancy_grid_t& msg) { onGrid(channel, msg); });
  }
  bus.subscribe<cairn::goal_t>("GOAL", [this](const cairn::goal_t& msg) { sink_.sticky("goal", goalFrame(msg)); });
  bus.subscribe<cairn::planner_status_t>("PLANNER_STATUS", [this](const cairn::planner_status_t& msg) {
    offer("planner", 10.0, plannerFrame(msg));
  });
  bus.subscribe<cairn::sonar_ranges_t>("SONAR", [this](const cairn::sonar_ranges_t& msg) { offer("sonar", 10.0, sonarFrame(msg)); });
  bus.subscribe<cairn::camera_markers_t>("CAMERA_MARKERS", [this](const cairn::camera_markers_t& msg) {
    offer("markers", 10.0, markersFrame(msg));
  });
  bus.subscribe<cairn::static_transform_t>("TF_STATIC", [this](const cairn::static_transform_t& msg) {
    if (!putBounded(transforms_, msg.child_frame_id, msg)) return bus_.countDropped("TF_STATIC", "too many frames");
    std::vector<cairn::static_transform_t> all;
    for (const auto& [child, t] : transforms_) all.push_back(t);
    sink_.sticky("tf", transformsFrame(all));
  });
  for (const std::string& channel : std::set<std::string>{"CMD_VEL", o.teleop.channel}) {
    bus.subscribe<cairn::twist_command_t>(channel, [this, channel](const cairn::twist_command_t& msg) {
      offer("cmd:" + channel, 20.0, commandFrame(channel, msg));
    });
  }
  bus.subscribe<cairn::pm_deputy_info_t>("PM_DEPUTY_INFO", [this](const cairn::pm_deputy_info_t& msg) {
    if (!putBounded(deputies_, msg.host, msg)) bus_.countDropped("PM_DEPUTY_INFO", "too many hosts");
  });
  bus.subscribe<cairn::pm_orders_t>("PM_ORDERS", [this](const cairn::pm_orders_t& msg) {
    for (const auto& c : msg.commands) {
      if (!putBounded(command_hosts_, c.name, c.host)) return bus_.countDropped("PM_ORDERS", "too many commands");
    }
  });
  bus.subscribe<cairn::process_status_t>("STATUS_.*", [this](const cairn::process_status_t& msg) {
    if (!putBounded(statuses_, msg.name, msg)) bus_.countDropped("STATUS_.*", "too many processes");
  });
  bus.subscribe<cairn::fusion_status_t>("FUSION_STATUS", [this](const cairn::fusion_status_t& msg) {
    sink_.sticky("fusion", fusionFrame(msg));
  });
  bus.subscribe<cairn::slam_status_t>("SLAM_STATUS", [this](const cairn::slam_status_t& msg) { sink_.sticky("slam", slamFrame(msg)); });
}

void DashboardView::everySecond() {
  sink_.sticky("channels", channelsFrame(meter_.rows(bus_.now())));
  std::vector<cairn::pm_deputy_info_t> deputies;
  for (const auto& [host, info] : deputies_) deputies.push_back(info);
  sink_.sticky("processes", processesFrame(deputies, command_hosts_));
  std::vector<cairn::process_status_t> statuses;
  for (const auto& [name, status] : statuses_) statuses.push_back(status);
  sink_.sticky("status", statusFrame(statuses));
}

std::string DashboardView::typeOf(const std::string& channel) const { return meter_.typeOf(channel); }

}  // namespace cairn::dashboard
