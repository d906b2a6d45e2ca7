#include "planner_node.h"

#include "bus/msg_conversion.h"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "planner_messages.h"
#include "planning/scan_points.h"

namespace cairn::planner {
namespace {

double seconds(Utime utime) { return utimeToSeconds(utime); }

}  // namespace

PlannerNode::PlannerNode(bus::Runtime& rt, PlannerProcessOptions options)
    : rt_(rt),
      options_(std::move(options)),
      navigator_(options_.navigator),
      T_base_laser_(options_.lidar_mount_xyyaw.pose()) {
  if (!options_.map_file.empty()) {
    try {
      navigator_.setMap(planning::loadMapFile(options_.map_file));
    } catch (const std::runtime_error& e) {
      throw options::Error(rt.flags().config_path + ": map_file: " + e.what());
    }
  }
  subscribe();
}

void PlannerNode::subscribe() {
  const ChannelOptions& ch = options_.channels;
  auto& bus = rt_.bus();
  if (options_.map_file.empty()) {
    bus.subscribe<cairn::occupancy_grid_t>(ch.map, [this, ch](const cairn::occupancy_grid_t& msg) {
      planning::OccupancyGrid grid;
      std::string error;
      if (!fromMsg(msg, &grid, &error) || !navigator_.setMap(grid)) {
        rt_.bus().countDropped(ch.map, error.empty() ? navigator_.status().reason : error);
      }
      publishStatusIfChanged();
    });
  }
  bus.subscribe<cairn::goal_t>(ch.goal, [this, ch](const cairn::goal_t& msg) {
    const std::optional<double> yaw = msg.has_yaw ? std::optional<double>(msg.yaw_rad) : std::nullopt;
    if (!navigator_.setGoal({msg.x_m, msg.y_m}, msg.tolerance_m, yaw)) rt_.bus().countDropped(ch.goal, navigator_.status().reason);
    publishStatusIfChanged();
  });
  // The bus drops non-finite poses; a pose older than the last one is stale.
  if (ch.pose_type == "wheel_odometry_t") {
    bus.subscribe<cairn::wheel_odometry_t>(ch.pose, [this](const cairn::wheel_odometry_t& msg) { onPose(msg.utime, fromMsg(msg)); });
  } else {
    bus.subscribe<cairn::pose2_stamped_t>(ch.pose, [this](const cairn::pose2_stamped_t& msg) { onPose(msg.utime, bus::fromMsg(msg)); });
  }
  bus.subscribe<cairn::laser_scan_t>(ch.scan, [this, ch](const cairn::laser_scan_t& msg) {
    LaserScan scan;
    if (!bus::fromMsg(msg, &scan)) {
      rt_.bus().countDropped(ch.scan, "array lengths disagree with num_beams");
      return;
    }
    const double range = options_.navigator.costmap.scan_obstacle_range_m;
    navigator_.setScan(planning::scanPoints(scan, T_base_laser_, range), seconds(rt_.now()));
  });
  bus.subscribe<cairn::sonar_ranges_t>(ch.sonar, [this, ch](const cairn::sonar_ranges_t& msg) {
    auto echoes = fromMsg(msg);
    if (echoes.empty() && msg.num_sonars > 0) {
      rt_.bus().countDropped(ch.sonar, "array lengths disagree with num_sonars");
      return;
    }
    navigator_.setSonar(std::move(echoes), seconds(rt_.now()));
  });
}

void PlannerNode::onPose(Utime stamp, const Pose2& T_map_base) {
  if (stamp < last_pose_utime_) {
    rt_.bus().countDropped(options_.channels.pose, "older than the last pose");
    return;
  }
  last_pose_utime_ = stamp;
  navigator_.setPose(T_map_base, seconds(rt_.now()));
}

void PlannerNode::control() {
  const Utime now = rt_.now();
  const planning::Twist cmd = navigator_.step(seconds(now));
  if (navigator_.takePathChanged()) rt_.bus().publish(options_.channels.path, toMsg(now, navigator_.path(), "map"));
  const bool active = navigator_.status().active;
  if (active || was_active_) {
    cairn::twist_command_t msg;
    msg.utime = now;
    msg.vx_mps = cmd.vx_mps;
    msg.yaw_rate_radps = cmd.yaw_rate_radps;
    rt_.bus().publish(options_.channels.cmd_vel, msg);
  }
  was_active_ = active;
  publishStatusIfChanged();
}

namespace {
int decisions(const planning::NavigatorStatus& s) { return s.goals_accepted + s.goals_rejected + s.maps_rejected; }
}  // namespace

void PlannerNode::publishStatusIfChanged() {
  // A decision is news even when it repeats the last one (the same bad goal twice).
  const auto& status = navigator_.status();
  if (status.state != last_state_ || status.reason != last_reason_ || decisions(status) != last_decisions_) publishStatus();
}

void PlannerNode::publishStatus() {
  const auto& status = navigator_.status();
  last_state_ = status.state;
  last_reason_ = status.reason;
  last_decisions_ = decisions(status);
  rt_.setState(status.state + (status.reason.empty() ? "" : ": " + status.reason));
  rt_.bus().publish(options_.channels.status, toMsg(rt_.now(), status));
}

}  // namespace cairn::planner
