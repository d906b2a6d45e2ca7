#include "planner_messages.h"

#include <cmath>

#include <zlib.h>

#include "core/angles.h"

namespace cairn::planner {

bool fromMsg(const cairn::occupancy_grid_t& msg, planning::OccupancyGrid* grid, std::string* error) {
  if (msg.width < 0 || msg.height < 0 || msg.num_bytes != static_cast<int32_t>(msg.data.size())) {
    *error = "bad size fields";
    return false;
  }
  if (std::abs(wrapAngle(msg.origin_yaw_rad)) > 1e-9) {
    *error = "rotated maps are not supported";
    return false;
  }
  const size_t n = static_cast<size_t>(msg.width) * static_cast<size_t>(msg.height);
  grid->width = msg.width;
  grid->height = msg.height;
  grid->resolution_m = msg.resolution_m;
  grid->origin_x_m = msg.origin_x_m;
  grid->origin_y_m = msg.origin_y_m;
  grid->cells.assign(n, -1);
  if (msg.compression == 0) {
    if (msg.data.size() != n) {
      *error = "cell count does not match width * height";
      return false;
    }
    std::copy(msg.data.begin(), msg.data.end(), reinterpret_cast<uint8_t*>(grid->cells.data()));
  } else if (msg.compression == 1) {
    uLongf size = static_cast<uLongf>(n);
    if (n > 0 && (uncompress(reinterpret_cast<Bytef*>(grid->cells.data()), &size, msg.data.data(),
                             static_cast<uLong>(msg.data.size())) != Z_OK ||
                  size != n)) {
      *error = "zlib data does not inflate to width * height cells";
      return false;
    }
  } else {
    *error = "unknown compression " + std::to_string(msg.compression);
    return false;
  }
  return grid->isValid(error);
}

cairn::occupancy_grid_t toMsg(Utime utime, const planning::OccupancyGrid& grid, bool compress) {
  cairn::occupancy_grid_t msg;
  msg.utime = utime;
  msg.frame_id = "map";
  msg.resolution_m = static_cast<float>(grid.resolution_m);
  msg.width = grid.width;
  msg.height = grid.height;
  msg.origin_x_m = grid.origin_x_m;
  msg.origin_y_m = grid.origin_y_m;
  msg.origin_yaw_rad = 0.0;
  msg.compression = compress ? 1 : 0;
  const auto* cells = reinterpret_cast<const Bytef*>(grid.cells.data());
  if (compress) {
    uLongf size = compressBound(static_cast<uLong>(grid.cells.size()));
    msg.data.resize(size);
    compress2(msg.data.data(), &size, cells, static_cast<uLong>(grid.cells.size()), Z_BEST_SPEED);
    msg.data.resize(size);
  } else {
    msg.data.assign(cells, cells + grid.cells.size());
  }
  msg.num_bytes = static_cast<int32_t>(msg.data.size());
  return msg;
}

Pose2 fromMsg(const cairn::wheel_odometry_t& msg) { return Pose2(msg.x_m, msg.y_m, msg.yaw_rad); }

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
