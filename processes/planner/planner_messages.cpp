#include "planner_messages.h"

#include <cmath>
#include <limits>

#include <cmath>


#include "bus/grid_conversion.h"
#include "core/angles.h"

namespace cairn::planner {

bool fromMsg(const cairn::occupancy_grid_t& msg, planning::OccupancyGrid* grid, std::string* error) {
  if (std::abs(wrapAngle(msg.origin_yaw_rad)) > 1e-9) {
    *error = "rotated maps are not supported";
    return false;
  }
  grid->width = msg.width;
  grid->height = msg.height;
  grid->resolution_m = msg.resolution_m;
  grid->origin_x_m = msg.origin_x_m;
  grid->origin_y_m = msg.origin_y_m;
  if (!bus::gridCells(msg, &grid->cells, error)) return false;
  return grid->isValid(error);
}

cairn::occupancy_grid_t toMsg(Utime utime, const planning::OccupancyGrid& grid, bool compress) {
  return bus::toGridMsg(utime, grid, compress);
}

Pose2 fromMsg(const cairn::wheel_odometry_t& msg) { return Pose2(msg.x_m, msg.y_m, msg.yaw_rad); }

std::vector<planning::SonarEcho> fromMsg(const cairn::sonar_ranges_t& msg) {
  const auto n = static_cast<size_t>(std::max(0, msg.num_sonars));
  std::vector<planning::SonarEcho> echoes;
  if (msg.ranges_m.size() != n || msg.angle_rad.size() != n || msg.x_m.size() != n || msg.y_m.size() != n) return echoes;
  for (size_t i = 0; i < n; ++i) {
    const double r = msg.ranges_m[i];
    const bool echo = std::isfinite(r) && r <= msg.range_max_m && r >= msg.range_min_m;
    echoes.push_back({{msg.x_m[i], msg.y_m[i]}, msg.angle_rad[i], msg.fov_rad,
                      echo ? r : std::numeric_limits<double>::infinity()});
  }
  return echoes;
}

cairn::path_t toMsg(Utime utime, const planning::Path2& path, const std::string& frame_id) {
  cairn::path_t msg;
  msg.utime = utime;
  msg.frame_id = frame_id;
  for (size_t i = 0; i < path.size(); ++i) {
    // Each pose faces the next one; the last keeps the heading of the final segment.
    const Eigen::Vector2d d = i + 1 < path.size() ? path[i + 1] - path[i] : (i > 0 ? path[i] - path[i - 1] : Eigen::Vector2d(1, 0));
    msg.poses.push_back({path[i].x(), path[i].y(), std::atan2(d.y(), d.x())});
  }
  msg.num_poses = static_cast<int32_t>(msg.poses.size());
  return msg;
}

cairn::planner_status_t toMsg(Utime utime, const planning::NavigatorStatus& status) {
  cairn::planner_status_t msg;
  msg.utime = utime;
  msg.state = status.state;
  msg.reason = status.reason;
  msg.plan_status = status.plan_status;
  msg.planner = status.planner;
  msg.plan_time_s = status.plan_time_s;
  msg.path_length_m = status.path_length_m;
  msg.distance_to_goal_m = status.distance_to_goal_m;
  msg.deviation_m = status.deviation_m;
  msg.replans = status.replans;
  msg.goals_accepted = status.goals_accepted;
  msg.goals_rejected = status.goals_rejected;
  msg.maps_rejected = status.maps_rejected;
  msg.active = status.active;
  msg.stopped = status.stopped;
  return msg;
}

}  // namespace cairn::planner
